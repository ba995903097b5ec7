<additional>
    <variableSpeedSign id="incident0" lanes="E6F6_0">
        <step time="185" speed="1.431"/>
        <step time="3738" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident1" lanes="H2I2_0">
        <step time="349" speed="3.084"/>
        <step time="3249" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident2" lanes="R1Q1_0">
        <step time="2005" speed="1.514"/>
        <step time="3035" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident3" lanes="I1I0_0">
        <step time="2011" speed="1.528"/>
        <step time="5513" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident4" lanes="I14J14_0">
        <step time="3627" speed="2.306"/>
        <step time="7183" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident5" lanes="O18P18_0">
        <step time="3755" speed="3.611"/>
        <step time="6453" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident6" lanes="Q7R7_0">
        <step time="3878" speed="2.209"/>
        <step time="6276" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident7" lanes="T7T6_0">
        <step time="3987" speed="4.111"/>
        <step time="5777" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident8" lanes="B6B7_0">
        <step time="4149" speed="2.000"/>
        <step time="7028" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident9" lanes="M11M10_0">
        <step time="5337" speed="1.875"/>
        <step time="6602" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident10" lanes="S9T9_0">
        <step time="5551" speed="2.153"/>
        <step time="7200" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident11" lanes="L13L14_0">
        <step time="6327" speed="2.361"/>
        <step time="7200" speed="-1"/>
    </variableSpeedSign>
    <flow id="surge0" from="H6G6" to="D19D18" begin="1350" end="4880" vehsPerHour="600" departLane="best" departSpeed="max"/>
    <flow id="surge1" from="A1A2" to="L2L1" begin="2184" end="4405" vehsPerHour="600" departLane="best" departSpeed="max"/>
    <flow id="surge2" from="P15Q15" to="P1P2" begin="3114" end="5991" vehsPerHour="600" departLane="best" departSpeed="max"/>
    <flow id="surge3" from="E18E17" to="L4L5" begin="3569" end="7043" vehsPerHour="600" departLane="best" departSpeed="max"/>
</additional>
