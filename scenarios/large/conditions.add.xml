<additional>
    <vType id="DEFAULT_VEHTYPE" speedFactor="normc(0.886,0.1,0.2,2)" tau="1.5"/>
    <variableSpeedSign id="incident0" lanes="J16J17_0">
        <step time="1155" speed="1.736"/>
        <step time="2919" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident1" lanes="I19I18_0">
        <step time="1470" speed="2.375"/>
        <step time="3958" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident2" lanes="N18M18_0">
        <step time="2201" speed="3.153"/>
        <step time="3349" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident3" lanes="H9H8_0">
        <step time="2375" speed="3.056"/>
        <step time="5420" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident4" lanes="N12M12_0">
        <step time="2405" speed="2.320"/>
        <step time="5055" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident5" lanes="M17M16_0">
        <step time="2583" speed="2.250"/>
        <step time="6161" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident6" lanes="A8A7_0">
        <step time="2626" speed="1.764"/>
        <step time="5734" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident7" lanes="H14H15_0">
        <step time="2701" speed="3.028"/>
        <step time="4034" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident8" lanes="D9D10_0">
        <step time="2873" speed="3.695"/>
        <step time="4450" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident9" lanes="R6R7_0">
        <step time="2973" speed="3.903"/>
        <step time="3942" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident10" lanes="S14S13_0">
        <step time="3400" speed="3.542"/>
        <step time="6773" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident11" lanes="N15N16_0">
        <step time="3485" speed="3.222"/>
        <step time="4617" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident12" lanes="M8N8_0">
        <step time="3629" speed="4.014"/>
        <step time="4637" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident13" lanes="L0K0_0">
        <step time="3646" speed="4.139"/>
        <step time="6481" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident14" lanes="G7H7_0">
        <step time="3866" speed="2.736"/>
        <step time="6855" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident15" lanes="L11K11_0">
        <step time="3949" speed="2.292"/>
        <step time="6773" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident16" lanes="L19M19_0">
        <step time="3965" speed="3.014"/>
        <step time="7200" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident17" lanes="N3M3_0">
        <step time="4127" speed="1.486"/>
        <step time="5189" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident18" lanes="H0G0_0">
        <step time="4885" speed="2.014"/>
        <step time="7200" speed="-1"/>
    </variableSpeedSign>
    <flow id="surge0" from="Q17P17" to="O5O6" begin="3669" end="5726" vehsPerHour="600" departLane="best" departSpeed="max"/>
</additional>
