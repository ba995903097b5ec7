<additional>
    <vType id="DEFAULT_VEHTYPE" speedFactor="normc(0.886,0.1,0.2,2)" tau="1.5"/>
    <variableSpeedSign id="incident0" lanes="J0I0_0">
        <step time="493" speed="2.847"/>
        <step time="3367" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident1" lanes="G4G5_0">
        <step time="950" speed="1.764"/>
        <step time="3983" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident2" lanes="G6H6_0">
        <step time="1444" speed="1.931"/>
        <step time="4837" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident3" lanes="E2E3_0">
        <step time="4175" speed="3.278"/>
        <step time="6852" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident4" lanes="E0D0_0">
        <step time="6065" speed="2.500"/>
        <step time="7200" speed="-1"/>
    </variableSpeedSign>
    <flow id="surge0" from="I1I0" to="H7H6" begin="3669" end="5726" vehsPerHour="600" departLane="best" departSpeed="max"/>
</additional>
