<additional>
    <variableSpeedSign id="incident0" lanes="G0G1_0">
        <step time="2050" speed="3.139"/>
        <step time="3996" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident1" lanes="E3D3_0">
        <step time="3111" speed="2.292"/>
        <step time="6430" speed="-1"/>
    </variableSpeedSign>
    <variableSpeedSign id="incident2" lanes="D8D7_0">
        <step time="5260" speed="2.375"/>
        <step time="7200" speed="-1"/>
    </variableSpeedSign>
    <flow id="surge0" from="E1F1" to="A8A7" begin="247" end="3381" vehsPerHour="600" departLane="best" departSpeed="max"/>
    <flow id="surge1" from="D0E0" to="B7A7" begin="1352" end="4887" vehsPerHour="600" departLane="best" departSpeed="max"/>
</additional>
