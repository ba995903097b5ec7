<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 11:00:48.049402 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/work/main/networks/small.net.xml"/>
    <output-trip-file value="scenarios/.small.p7suraso/background.trips.xml"/>
    <route-file value="scenarios/.small.p7suraso/background.rou.xml"/>
    <prefix value="bg"/>
    <fringe-factor value="5"/>
    <seed value="673228719"/>
    <min-distance value="400.0"/>
    <insertion-rate value="667.7 774.2 1030.5 1483.4 2040.3 2442.3 2442.3 2040.3 1483.4 1030.5 774.2 667.7"/>
    <binomial value="4"/>
</configuration>
-->

<!-- generated on 2026-12-13T11:00:47.987598+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/work/main/networks/small.net.xml"/>
        <route-files value="scenarios/.small.p7suraso/background.trips.xml"/>
    </input>

    <output>
        <output-file value="scenarios/.small.p7suraso/background.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="bg0" depart="0.00">
        <route edges="C4D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1" depart="5.00">
        <route edges="D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg2" depart="11.00">
        <route edges="C0C1 C1D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg3" depart="13.00">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg4" depart="16.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg5" depart="17.00">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg6" depart="18.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg7" depart="21.00">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg8" depart="22.00">
        <route edges="D4D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg9" depart="29.00">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg10" depart="32.00">
        <route edges="E3D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg11" depart="37.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg12" depart="48.00">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg13" depart="49.00">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg14" depart="55.00">
        <route edges="D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg15" depart="68.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg16" depart="78.00">
        <route edges="B2C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg17" depart="79.00">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg18" depart="86.00">
        <route edges="E4E3 E3D3 D3C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg19" depart="87.00">
        <route edges="A4A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg20" depart="94.00">
        <route edges="B0B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg21" depart="97.00">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg22" depart="99.00">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg23" depart="100.00">
        <route edges="E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg24" depart="107.00">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg25" depart="116.00">
        <route edges="B3B4 B4C4 C4C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg26" depart="120.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg27" depart="121.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg28" depart="129.00">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg29" depart="134.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg30" depart="138.00">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg31" depart="142.00">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg32" depart="145.00">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg33" depart="156.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg34" depart="160.00">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg35" depart="161.00">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg36" depart="161.00">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg37" depart="167.00">
        <route edges="C1B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg38" depart="175.00">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg39" depart="180.00">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg40" depart="184.00">
        <route edges="C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg41" depart="191.00">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg42" depart="192.00">
        <route edges="E2D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg43" depart="194.00">
        <route edges="E4D4 D4C4 C4C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg44" depart="207.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg45" depart="214.00">
        <route edges="D2C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg46" depart="214.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg47" depart="215.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg48" depart="220.00">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg49" depart="228.00">
        <route edges="C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg50" depart="229.00">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg51" depart="244.00">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg52" depart="256.00">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg53" depart="259.00">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg54" depart="271.00">
        <route edges="A4B4 B4C4 C4C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg55" depart="288.00">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg56" depart="304.00">
        <route edges="D1D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg57" depart="305.00">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg58" depart="309.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg59" depart="312.00">
        <route edges="A2B2 B2C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg60" depart="318.00">
        <route edges="A3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg61" depart="322.00">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg62" depart="322.00">
        <route edges="E1E2 E2E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg63" depart="325.00">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg64" depart="325.00">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg65" depart="327.00">
        <route edges="C1C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg66" depart="327.00">
        <route edges="C1B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg67" depart="327.00">
        <route edges="A3A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg68" depart="329.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg69" depart="340.00">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg70" depart="340.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg71" depart="342.00">
        <route edges="E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg72" depart="342.00">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg73" depart="345.00">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg74" depart="352.00">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg75" depart="352.00">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg76" depart="366.00">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg77" depart="366.00">
        <route edges="A3B3 B3B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg78" depart="369.00">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg79" depart="369.00">
        <route edges="C3C2 C2C1 C1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg80" depart="376.00">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg81" depart="376.00">
        <route edges="A1B1 B1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg82" depart="391.00">
        <route edges="C3D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg83" depart="392.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg84" depart="400.00">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg85" depart="401.00">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg86" depart="406.00">
        <route edges="D2D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg87" depart="407.00">
        <route edges="E3D3 D3D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg88" depart="410.00">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg89" depart="424.00">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg90" depart="427.00">
        <route edges="A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg91" depart="428.00">
        <route edges="D4C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="bg92" depart="432.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg93" depart="435.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg94" depart="436.00">
        <route edges="D1C1 C1B1 B1B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg95" depart="439.00">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg96" depart="442.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg97" depart="444.00">
        <route edges="C1C0 C0B0 B0B1 B1C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg98" depart="448.00">
        <route edges="C1C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg99" depart="451.00">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg100" depart="453.00">
        <route edges="D0D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg101" depart="462.00">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg102" depart="463.00">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg103" depart="464.00">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg104" depart="468.00">
        <route edges="E2D2 D2D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg105" depart="485.00">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg106" depart="494.00">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg107" depart="502.00">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="bg108" depart="510.00">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg109" depart="513.00">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg110" depart="514.00">
        <route edges="D3D2 D2C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg111" depart="520.00">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg112" depart="523.00">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg113" depart="531.00">
        <route edges="E4E3 E3E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg114" depart="537.00">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg115" depart="547.00">
        <route edges="D4D3 D3C3 C3C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg116" depart="560.00">
        <route edges="B0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg117" depart="579.00">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg118" depart="604.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg119" depart="606.00">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg120" depart="608.00">
        <route edges="D4C4 C4B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg121" depart="612.00">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg122" depart="614.00">
        <route edges="E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg123" depart="614.00">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg124" depart="615.00">
        <route edges="A3A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg125" depart="623.00">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg126" depart="625.00">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg127" depart="632.00">
        <route edges="D0D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg128" depart="634.00">
        <route edges="A3B3 B3B2 B2B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg129" depart="635.00">
        <route edges="C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg130" depart="636.00">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg131" depart="643.00">
        <route edges="C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg132" depart="644.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg133" depart="652.00">
        <route edges="D2E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg134" depart="654.00">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg135" depart="654.00">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg136" depart="659.00">
        <route edges="B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg137" depart="663.00">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg138" depart="672.00">
        <route edges="B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg139" depart="678.00">
        <route edges="B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg140" depart="678.00">
        <route edges="D2D3 D3E3 E3E2 E2D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg141" depart="683.00">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg142" depart="684.00">
        <route edges="E2D2 D2C2 C2B2 B2B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg143" depart="691.00">
        <route edges="C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg144" depart="695.00">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg145" depart="699.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg146" depart="705.00">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg147" depart="715.00">
        <route edges="C2D2 D2E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg148" depart="717.00">
        <route edges="D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg149" depart="721.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg150" depart="724.00">
        <route edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg151" depart="727.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg152" depart="740.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg153" depart="741.00">
        <route edges="A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg154" depart="742.00">
        <route edges="C4C3 C3C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg155" depart="745.00">
        <route edges="B2C2 C2C1 C1C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg156" depart="746.00">
        <route edges="C3C2 C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg157" depart="747.00">
        <route edges="C4C3 C3C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg158" depart="747.00">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg159" depart="752.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg160" depart="755.00">
        <route edges="A1B1 B1C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg161" depart="757.00">
        <route edges="E2D2 D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg162" depart="759.00">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg163" depart="761.00">
        <route edges="C4D4 D4D3 D3C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg164" depart="765.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg165" depart="776.00">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg166" depart="780.00">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg167" depart="780.00">
        <route edges="A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg168" depart="784.00">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2"/>
    </vehicle>
    <vehicle id="bg169" depart="785.00">
        <route edges="A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg170" depart="792.00">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg171" depart="794.00">
        <route edges="D3E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg172" depart="803.00">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg173" depart="812.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg174" depart="816.00">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg175" depart="816.00">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg176" depart="818.00">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg177" depart="825.00">
        <route edges="D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg178" depart="827.00">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg179" depart="838.00">
        <route edges="D0C0 C0C1 C1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg180" depart="844.00">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg181" depart="845.00">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg182" depart="845.00">
        <route edges="E4E3 E3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg183" depart="848.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg184" depart="849.00">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg185" depart="850.00">
        <route edges="C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg186" depart="853.00">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg187" depart="855.00">
        <route edges="E2E3 E3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg188" depart="856.00">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg189" depart="856.00">
        <route edges="C0B0 B0B1 B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg190" depart="859.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg191" depart="860.00">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg192" depart="863.00">
        <route edges="D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg193" depart="864.00">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg194" depart="875.00">
        <route edges="D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg195" depart="880.00">
        <route edges="B1C1 C1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg196" depart="885.00">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg197" depart="885.00">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg198" depart="893.00">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg199" depart="893.00">
        <route edges="E3E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg200" depart="895.00">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg201" depart="895.00">
        <route edges="A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg202" depart="897.00">
        <route edges="D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg203" depart="900.00">
        <route edges="C2D2 D2D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg204" depart="902.00">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg205" depart="904.00">
        <route edges="C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg206" depart="908.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="bg207" depart="913.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg208" depart="915.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg209" depart="915.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg210" depart="917.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1E2"/>
    </vehicle>
    <vehicle id="bg211" depart="917.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg212" depart="923.00">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg213" depart="924.00">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg214" depart="927.00">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg215" depart="929.00">
        <route edges="B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg216" depart="931.00">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg217" depart="931.00">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg218" depart="933.00">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg219" depart="935.00">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg220" depart="935.00">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg221" depart="939.00">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg222" depart="943.00">
        <route edges="E1D1 D1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg223" depart="947.00">
        <route edges="B1C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg224" depart="948.00">
        <route edges="D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg225" depart="950.00">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg226" depart="953.00">
        <route edges="C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg227" depart="955.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg228" depart="955.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg229" depart="955.00">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg230" depart="964.00">
        <route edges="C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg231" depart="970.00">
        <route edges="D2D1 D1E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg232" depart="973.00">
        <route edges="D1C1 C1C2 C2D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg233" depart="973.00">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg234" depart="973.00">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg235" depart="980.00">
        <route edges="D0D1 D1D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg236" depart="981.00">
        <route edges="B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg237" depart="981.00">
        <route edges="B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg238" depart="984.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg239" depart="985.00">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg240" depart="986.00">
        <route edges="B3C3 C3D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg241" depart="987.00">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg242" depart="988.00">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg243" depart="989.00">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg244" depart="989.00">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg245" depart="991.00">
        <route edges="B2B1 B1A1 A1A2 A2B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg246" depart="992.00">
        <route edges="C4C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg247" depart="993.00">
        <route edges="C2C1 C1C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg248" depart="995.00">
        <route edges="E1D1 D1C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg249" depart="999.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg250" depart="1004.00">
        <route edges="E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg251" depart="1006.00">
        <route edges="C2D2 D2D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg252" depart="1008.00">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg253" depart="1009.00">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg254" depart="1012.00">
        <route edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg255" depart="1013.00">
        <route edges="E1D1 D1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg256" depart="1014.00">
        <route edges="B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg257" depart="1014.00">
        <route edges="E1D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg258" depart="1015.00">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg259" depart="1015.00">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1E1"/>
    </vehicle>
    <vehicle id="bg260" depart="1018.00">
        <route edges="E4D4 D4D3 D3D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg261" depart="1021.00">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg262" depart="1022.00">
        <route edges="B2C2 C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg263" depart="1024.00">
        <route edges="A0A1 A1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg264" depart="1027.00">
        <route edges="B4B3 B3B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg265" depart="1027.00">
        <route edges="C2B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg266" depart="1028.00">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg267" depart="1029.00">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg268" depart="1029.00">
        <route edges="C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg269" depart="1031.00">
        <route edges="B3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg270" depart="1032.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg271" depart="1033.00">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg272" depart="1034.00">
        <route edges="D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg273" depart="1043.00">
        <route edges="D4D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg274" depart="1045.00">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg275" depart="1049.00">
        <route edges="D3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg276" depart="1050.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg277" depart="1050.00">
        <route edges="D2C2 C2C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg278" depart="1051.00">
        <route edges="E1D1 D1C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg279" depart="1055.00">
        <route edges="B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg280" depart="1055.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg281" depart="1058.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg282" depart="1058.00">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg283" depart="1061.00">
        <route edges="D3E3 E3E2 E2D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg284" depart="1063.00">
        <route edges="A3B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg285" depart="1066.00">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg286" depart="1068.00">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg287" depart="1072.00">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg288" depart="1075.00">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg289" depart="1076.00">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg290" depart="1083.00">
        <route edges="A4A3 A3A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg291" depart="1089.00">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg292" depart="1105.00">
        <route edges="C0C1 C1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg293" depart="1105.00">
        <route edges="A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg294" depart="1105.00">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg295" depart="1107.00">
        <route edges="C3D3 D3D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg296" depart="1108.00">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg297" depart="1109.00">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg298" depart="1110.00">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg299" depart="1112.00">
        <route edges="A3A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg300" depart="1113.00">
        <route edges="C0D0 D0D1 D1C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg301" depart="1113.00">
        <route edges="A2A3 A3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg302" depart="1120.00">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg303" depart="1122.00">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="bg304" depart="1126.00">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg305" depart="1127.00">
        <route edges="D3D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg306" depart="1127.00">
        <route edges="B4C4 C4C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg307" depart="1129.00">
        <route edges="B3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg308" depart="1130.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg309" depart="1131.00">
        <route edges="A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg310" depart="1135.00">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg311" depart="1135.00">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg312" depart="1137.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg313" depart="1138.00">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg314" depart="1139.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg315" depart="1139.00">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg316" depart="1142.00">
        <route edges="C2C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg317" depart="1142.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg318" depart="1142.00">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg319" depart="1148.00">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg320" depart="1153.00">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg321" depart="1154.00">
        <route edges="C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg322" depart="1158.00">
        <route edges="E3E2 E2D2 D2D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg323" depart="1158.00">
        <route edges="B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg324" depart="1161.00">
        <route edges="B4C4 C4C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg325" depart="1165.00">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg326" depart="1167.00">
        <route edges="E2E3 E3D3 D3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg327" depart="1167.00">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg328" depart="1170.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg329" depart="1171.00">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg330" depart="1172.00">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg331" depart="1175.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg332" depart="1175.00">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3B3"/>
    </vehicle>
    <vehicle id="bg333" depart="1176.00">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg334" depart="1179.00">
        <route edges="C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg335" depart="1179.00">
        <route edges="D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg336" depart="1187.00">
        <route edges="D3D2 D2C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg337" depart="1192.00">
        <route edges="B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg338" depart="1193.00">
        <route edges="C4C3 C3C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg339" depart="1200.00">
        <route edges="C2D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg340" depart="1202.00">
        <route edges="B1B2 B2C2 C2C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg341" depart="1203.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg342" depart="1206.00">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg343" depart="1207.00">
        <route edges="A0A1 A1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg344" depart="1208.00">
        <route edges="A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg345" depart="1210.00">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg346" depart="1215.00">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg347" depart="1215.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg348" depart="1216.00">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg349" depart="1219.00">
        <route edges="C3C4 C4D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="bg350" depart="1220.00">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg351" depart="1222.00">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg352" depart="1225.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg353" depart="1229.00">
        <route edges="A0B0 B0C0 C0C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg354" depart="1229.00">
        <route edges="E3E4 E4D4 D4C4 C4C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg355" depart="1232.00">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg356" depart="1233.00">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg357" depart="1235.00">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg358" depart="1241.00">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg359" depart="1242.00">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="bg360" depart="1243.00">
        <route edges="D3E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg361" depart="1243.00">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg362" depart="1244.00">
        <route edges="A2B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg363" depart="1247.00">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg364" depart="1247.00">
        <route edges="B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg365" depart="1248.00">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg366" depart="1250.00">
        <route edges="B3B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg367" depart="1250.00">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg368" depart="1255.00">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg369" depart="1259.00">
        <route edges="D3E3 E3E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg370" depart="1260.00">
        <route edges="E1E2 E2E3 E3D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg371" depart="1260.00">
        <route edges="C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg372" depart="1260.00">
        <route edges="C4B4 B4B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg373" depart="1263.00">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg374" depart="1267.00">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg375" depart="1269.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg376" depart="1273.00">
        <route edges="D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg377" depart="1282.00">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg378" depart="1282.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg379" depart="1285.00">
        <route edges="D4E4 E4E3 E3E2 E2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg380" depart="1289.00">
        <route edges="D4E4 E4E3 E3E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg381" depart="1290.00">
        <route edges="A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg382" depart="1290.00">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg383" depart="1292.00">
        <route edges="B0B1 B1C1 C1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg384" depart="1295.00">
        <route edges="E0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg385" depart="1295.00">
        <route edges="C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg386" depart="1296.00">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg387" depart="1298.00">
        <route edges="D2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg388" depart="1298.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg389" depart="1299.00">
        <route edges="C3C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg390" depart="1300.00">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg391" depart="1302.00">
        <route edges="E0D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg392" depart="1302.00">
        <route edges="B4A4 A4A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg393" depart="1303.00">
        <route edges="B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg394" depart="1306.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg395" depart="1306.00">
        <route edges="E0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg396" depart="1307.00">
        <route edges="D2D1 D1C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg397" depart="1308.00">
        <route edges="D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg398" depart="1309.00">
        <route edges="D2C2 C2C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg399" depart="1311.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg400" depart="1315.00">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg401" depart="1315.00">
        <route edges="D0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg402" depart="1316.00">
        <route edges="B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg403" depart="1317.00">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg404" depart="1318.00">
        <route edges="C3B3 B3B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg405" depart="1319.00">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg406" depart="1322.00">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg407" depart="1325.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg408" depart="1327.00">
        <route edges="A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg409" depart="1329.00">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg410" depart="1329.00">
        <route edges="D2C2 C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg411" depart="1332.00">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg412" depart="1334.00">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg413" depart="1334.00">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg414" depart="1335.00">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg415" depart="1337.00">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg416" depart="1340.00">
        <route edges="D3C3 C3C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg417" depart="1344.00">
        <route edges="A4A3 A3B3 B3C3 C3C4 C4D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg418" depart="1344.00">
        <route edges="A4A3 A3A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg419" depart="1344.00">
        <route edges="E1E2 E2D2 D2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg420" depart="1345.00">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg421" depart="1349.00">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg422" depart="1351.00">
        <route edges="E3E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg423" depart="1352.00">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg424" depart="1353.00">
        <route edges="D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg425" depart="1357.00">
        <route edges="A1A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg426" depart="1358.00">
        <route edges="C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg427" depart="1359.00">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg428" depart="1359.00">
        <route edges="A3B3 B3C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg429" depart="1363.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg430" depart="1365.00">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg431" depart="1366.00">
        <route edges="D3D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg432" depart="1367.00">
        <route edges="A3A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg433" depart="1369.00">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg434" depart="1369.00">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg435" depart="1370.00">
        <route edges="E3D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg436" depart="1372.00">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg437" depart="1373.00">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg438" depart="1374.00">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg439" depart="1374.00">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg440" depart="1378.00">
        <route edges="B1C1 C1C2 C2C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg441" depart="1380.00">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg442" depart="1381.00">
        <route edges="C2C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg443" depart="1384.00">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg444" depart="1385.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg445" depart="1386.00">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg446" depart="1392.00">
        <route edges="A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg447" depart="1394.00">
        <route edges="E1D1 D1C1 C1B1 B1B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg448" depart="1397.00">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg449" depart="1398.00">
        <route edges="E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg450" depart="1398.00">
        <route edges="C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg451" depart="1402.00">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg452" depart="1403.00">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg453" depart="1405.00">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg454" depart="1407.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg455" depart="1408.00">
        <route edges="B1B2 B2B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg456" depart="1411.00">
        <route edges="C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg457" depart="1412.00">
        <route edges="B1C1 C1D1 D1E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg458" depart="1416.00">
        <route edges="E4D4 D4D3 D3D2 D2E2 E2E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg459" depart="1416.00">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg460" depart="1417.00">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg461" depart="1418.00">
        <route edges="C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg462" depart="1419.00">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg463" depart="1421.00">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg464" depart="1422.00">
        <route edges="D4D3 D3C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg465" depart="1424.00">
        <route edges="B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg466" depart="1425.00">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg467" depart="1432.00">
        <route edges="C4B4 B4B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg468" depart="1433.00">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg469" depart="1434.00">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg470" depart="1436.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg471" depart="1438.00">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg472" depart="1439.00">
        <route edges="B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg473" depart="1439.00">
        <route edges="B4C4 C4C3 C3C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg474" depart="1440.00">
        <route edges="C3C4 C4B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg475" depart="1441.00">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg476" depart="1443.00">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg477" depart="1445.00">
        <route edges="D0D1 D1D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg478" depart="1446.00">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg479" depart="1447.00">
        <route edges="D2D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg480" depart="1452.00">
        <route edges="C1C2 C2C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg481" depart="1453.00">
        <route edges="A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg482" depart="1454.00">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg483" depart="1462.00">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg484" depart="1463.00">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg485" depart="1463.00">
        <route edges="C3C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg486" depart="1463.00">
        <route edges="C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg487" depart="1465.00">
        <route edges="C4D4 D4D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg488" depart="1467.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg489" depart="1474.00">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg490" depart="1476.00">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg491" depart="1477.00">
        <route edges="A1B1 B1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg492" depart="1477.00">
        <route edges="D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg493" depart="1479.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg494" depart="1482.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg495" depart="1483.00">
        <route edges="B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg496" depart="1486.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg497" depart="1486.00">
        <route edges="C2C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg498" depart="1488.00">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg499" depart="1493.00">
        <route edges="B2B3 B3C3 C3C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg500" depart="1493.00">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg501" depart="1494.00">
        <route edges="B0B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg502" depart="1501.00">
        <route edges="B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg503" depart="1501.00">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg504" depart="1508.00">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg505" depart="1511.00">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg506" depart="1514.00">
        <route edges="E1D1 D1D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg507" depart="1517.00">
        <route edges="C2C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg508" depart="1517.00">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg509" depart="1519.00">
        <route edges="D0E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg510" depart="1520.00">
        <route edges="D2E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg511" depart="1522.00">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg512" depart="1523.00">
        <route edges="B0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg513" depart="1524.00">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg514" depart="1524.00">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg515" depart="1526.00">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg516" depart="1527.00">
        <route edges="C2C3 C3C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg517" depart="1527.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg518" depart="1530.00">
        <route edges="A4B4 B4B3 B3B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg519" depart="1531.00">
        <route edges="B4C4 C4C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg520" depart="1531.00">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg521" depart="1533.00">
        <route edges="C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg522" depart="1534.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg523" depart="1538.00">
        <route edges="C4B4 B4A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg524" depart="1539.00">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg525" depart="1540.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg526" depart="1540.00">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg527" depart="1543.00">
        <route edges="D2D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg528" depart="1544.00">
        <route edges="A4A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg529" depart="1544.00">
        <route edges="B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg530" depart="1545.00">
        <route edges="E3E4 E4D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg531" depart="1545.00">
        <route edges="B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg532" depart="1545.00">
        <route edges="D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg533" depart="1546.00">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg534" depart="1547.00">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg535" depart="1549.00">
        <route edges="B3C3 C3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg536" depart="1554.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg537" depart="1554.00">
        <route edges="B2B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg538" depart="1555.00">
        <route edges="B1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg539" depart="1556.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg540" depart="1557.00">
        <route edges="D2D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg541" depart="1557.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg542" depart="1559.00">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg543" depart="1560.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg544" depart="1563.00">
        <route edges="B4C4 C4C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg545" depart="1564.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg546" depart="1565.00">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3E3"/>
    </vehicle>
    <vehicle id="bg547" depart="1568.00">
        <route edges="C1D1 D1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg548" depart="1568.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg549" depart="1573.00">
        <route edges="B0B1 B1C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg550" depart="1577.00">
        <route edges="B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg551" depart="1581.00">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg552" depart="1582.00">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="bg553" depart="1582.00">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg554" depart="1584.00">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg555" depart="1586.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg556" depart="1587.00">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg557" depart="1591.00">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg558" depart="1592.00">
        <route edges="E0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg559" depart="1594.00">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg560" depart="1595.00">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg561" depart="1597.00">
        <route edges="A2B2 B2C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg562" depart="1598.00">
        <route edges="D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg563" depart="1599.00">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg564" depart="1600.00">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg565" depart="1601.00">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg566" depart="1602.00">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg567" depart="1604.00">
        <route edges="C4B4 B4B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg568" depart="1608.00">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg569" depart="1608.00">
        <route edges="C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg570" depart="1609.00">
        <route edges="C3C2 C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg571" depart="1610.00">
        <route edges="D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg572" depart="1611.00">
        <route edges="D0D1 D1D2 D2E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg573" depart="1613.00">
        <route edges="D3D2 D2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg574" depart="1621.00">
        <route edges="A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg575" depart="1623.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg576" depart="1623.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg577" depart="1624.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg578" depart="1626.00">
        <route edges="D0E0 E0E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg579" depart="1632.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg580" depart="1633.00">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg581" depart="1634.00">
        <route edges="E3D3 D3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg582" depart="1636.00">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg583" depart="1639.00">
        <route edges="D3D2 D2D1 D1E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg584" depart="1641.00">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg585" depart="1641.00">
        <route edges="E4D4 D4D3 D3D2 D2E2 E2E1 E1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg586" depart="1641.00">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg587" depart="1643.00">
        <route edges="C1C2 C2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg588" depart="1649.00">
        <route edges="A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg589" depart="1649.00">
        <route edges="D2D1 D1C1 C1C2 C2D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg590" depart="1650.00">
        <route edges="A0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg591" depart="1652.00">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg592" depart="1653.00">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg593" depart="1653.00">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg594" depart="1653.00">
        <route edges="C4D4 D4D3 D3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg595" depart="1654.00">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg596" depart="1655.00">
        <route edges="E2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg597" depart="1655.00">
        <route edges="D0C0 C0C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg598" depart="1656.00">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg599" depart="1657.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg600" depart="1659.00">
        <route edges="D4D3 D3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg601" depart="1659.00">
        <route edges="C2B2 B2B3 B3B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg602" depart="1662.00">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg603" depart="1663.00">
        <route edges="C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg604" depart="1665.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg605" depart="1669.00">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg606" depart="1669.00">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg607" depart="1670.00">
        <route edges="D4D3 D3D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg608" depart="1671.00">
        <route edges="B0B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg609" depart="1673.00">
        <route edges="E3D3 D3D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg610" depart="1676.00">
        <route edges="C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg611" depart="1676.00">
        <route edges="B3B2 B2C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg612" depart="1676.00">
        <route edges="B1B2 B2B3 B3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg613" depart="1678.00">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg614" depart="1683.00">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg615" depart="1683.00">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg616" depart="1684.00">
        <route edges="B2C2 C2D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg617" depart="1684.00">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg618" depart="1689.00">
        <route edges="C1C2 C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg619" depart="1690.00">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg620" depart="1691.00">
        <route edges="D3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg621" depart="1692.00">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg622" depart="1692.00">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg623" depart="1693.00">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg624" depart="1695.00">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg625" depart="1695.00">
        <route edges="C4D4 D4D3 D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg626" depart="1696.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg627" depart="1696.00">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg628" depart="1701.00">
        <route edges="A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg629" depart="1702.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg630" depart="1702.00">
        <route edges="B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg631" depart="1704.00">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg632" depart="1704.00">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg633" depart="1705.00">
        <route edges="D3E3 E3E2 E2E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg634" depart="1708.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg635" depart="1709.00">
        <route edges="D2C2 C2C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg636" depart="1709.00">
        <route edges="C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg637" depart="1712.00">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg638" depart="1712.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg639" depart="1713.00">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg640" depart="1713.00">
        <route edges="E2E1 E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg641" depart="1716.00">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg642" depart="1716.00">
        <route edges="E2E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg643" depart="1717.00">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg644" depart="1718.00">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg645" depart="1720.00">
        <route edges="E2E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg646" depart="1721.00">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg647" depart="1726.00">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg648" depart="1726.00">
        <route edges="A4B4 B4B3 B3C3"/>
    </vehicle>
    <vehicle id="bg649" depart="1727.00">
        <route edges="C3C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg650" depart="1730.00">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg651" depart="1732.00">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg652" depart="1732.00">
        <route edges="A2B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg653" depart="1733.00">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg654" depart="1735.00">
        <route edges="C1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg655" depart="1737.00">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg656" depart="1739.00">
        <route edges="D2C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg657" depart="1741.00">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg658" depart="1742.00">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg659" depart="1742.00">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg660" depart="1746.00">
        <route edges="D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg661" depart="1747.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg662" depart="1748.00">
        <route edges="B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg663" depart="1749.00">
        <route edges="D4D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg664" depart="1752.00">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg665" depart="1754.00">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg666" depart="1755.00">
        <route edges="A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg667" depart="1757.00">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg668" depart="1758.00">
        <route edges="C3C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg669" depart="1763.00">
        <route edges="C4B4 B4B3 B3B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg670" depart="1763.00">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg671" depart="1763.00">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg672" depart="1764.00">
        <route edges="C2C3 C3D3 D3D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg673" depart="1765.00">
        <route edges="E2D2 D2C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg674" depart="1766.00">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg675" depart="1767.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg676" depart="1767.00">
        <route edges="C4D4 D4D3 D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg677" depart="1769.00">
        <route edges="C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg678" depart="1770.00">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg679" depart="1771.00">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg680" depart="1772.00">
        <route edges="D4C4 C4B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg681" depart="1773.00">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg682" depart="1773.00">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg683" depart="1774.00">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg684" depart="1775.00">
        <route edges="A2A3 A3B3 B3B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg685" depart="1775.00">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg686" depart="1777.00">
        <route edges="E3E2 E2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg687" depart="1777.00">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg688" depart="1778.00">
        <route edges="E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg689" depart="1779.00">
        <route edges="D4E4 E4E3 E3E2 E2D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg690" depart="1779.00">
        <route edges="A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg691" depart="1782.00">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg692" depart="1782.00">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg693" depart="1784.00">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg694" depart="1784.00">
        <route edges="A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg695" depart="1791.00">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg696" depart="1792.00">
        <route edges="A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg697" depart="1795.00">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg698" depart="1797.00">
        <route edges="E0E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg699" depart="1798.00">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg700" depart="1798.00">
        <route edges="D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg701" depart="1803.00">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg702" depart="1804.00">
        <route edges="D4C4 C4C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg703" depart="1805.00">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg704" depart="1806.00">
        <route edges="E2D2 D2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg705" depart="1808.00">
        <route edges="C4B4 B4B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg706" depart="1808.00">
        <route edges="A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg707" depart="1808.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg708" depart="1814.00">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg709" depart="1817.00">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg710" depart="1819.00">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg711" depart="1820.00">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg712" depart="1822.00">
        <route edges="B3B2 B2B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg713" depart="1824.00">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg714" depart="1824.00">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg715" depart="1825.00">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg716" depart="1827.00">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg717" depart="1830.00">
        <route edges="E3D3 D3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg718" depart="1832.00">
        <route edges="B0B1 B1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg719" depart="1832.00">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg720" depart="1833.00">
        <route edges="E3E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg721" depart="1834.00">
        <route edges="B3B4 B4C4 C4C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg722" depart="1835.00">
        <route edges="C4C3 C3C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg723" depart="1837.00">
        <route edges="D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg724" depart="1837.00">
        <route edges="B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg725" depart="1838.00">
        <route edges="C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg726" depart="1840.00">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg727" depart="1841.00">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg728" depart="1842.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg729" depart="1843.00">
        <route edges="B1B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg730" depart="1844.00">
        <route edges="E2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg731" depart="1845.00">
        <route edges="E2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg732" depart="1845.00">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg733" depart="1845.00">
        <route edges="B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg734" depart="1846.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg735" depart="1846.00">
        <route edges="D3D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg736" depart="1848.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg737" depart="1849.00">
        <route edges="B1B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg738" depart="1851.00">
        <route edges="A3A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg739" depart="1854.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg740" depart="1858.00">
        <route edges="E4D4 D4C4 C4C3 C3C2"/>
    </vehicle>
    <vehicle id="bg741" depart="1858.00">
        <route edges="A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg742" depart="1859.00">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg743" depart="1859.00">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg744" depart="1859.00">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1D1"/>
    </vehicle>
    <vehicle id="bg745" depart="1861.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg746" depart="1862.00">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg747" depart="1863.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg748" depart="1867.00">
        <route edges="A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg749" depart="1870.00">
        <route edges="B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg750" depart="1871.00">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg751" depart="1872.00">
        <route edges="C0D0 D0E0 E0E1 E1E2"/>
    </vehicle>
    <vehicle id="bg752" depart="1873.00">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg753" depart="1874.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg754" depart="1877.00">
        <route edges="D4C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg755" depart="1878.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg756" depart="1879.00">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg757" depart="1879.00">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg758" depart="1879.00">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg759" depart="1881.00">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg760" depart="1881.00">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg761" depart="1881.00">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg762" depart="1885.00">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg763" depart="1886.00">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg764" depart="1887.00">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg765" depart="1887.00">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg766" depart="1888.00">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg767" depart="1891.00">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg768" depart="1893.00">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg769" depart="1893.00">
        <route edges="D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg770" depart="1894.00">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg771" depart="1894.00">
        <route edges="D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg772" depart="1895.00">
        <route edges="B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg773" depart="1896.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg774" depart="1897.00">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg775" depart="1898.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg776" depart="1898.00">
        <route edges="B1C1 C1D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg777" depart="1900.00">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg778" depart="1903.00">
        <route edges="A3A2 A2B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg779" depart="1903.00">
        <route edges="A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg780" depart="1904.00">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg781" depart="1905.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg782" depart="1908.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg783" depart="1911.00">
        <route edges="B3C3 C3C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg784" depart="1912.00">
        <route edges="E4D4 D4D3 D3D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg785" depart="1913.00">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg786" depart="1915.00">
        <route edges="C3C2 C2D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg787" depart="1916.00">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg788" depart="1917.00">
        <route edges="B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg789" depart="1918.00">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg790" depart="1919.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg791" depart="1921.00">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg792" depart="1921.00">
        <route edges="A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg793" depart="1921.00">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg794" depart="1923.00">
        <route edges="B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg795" depart="1924.00">
        <route edges="A1B1 B1B2 B2B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg796" depart="1925.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg797" depart="1927.00">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg798" depart="1928.00">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg799" depart="1931.00">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg800" depart="1932.00">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg801" depart="1932.00">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg802" depart="1933.00">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg803" depart="1934.00">
        <route edges="B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg804" depart="1935.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg805" depart="1936.00">
        <route edges="D1D2 D2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg806" depart="1937.00">
        <route edges="B3B4 B4C4 C4C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg807" depart="1939.00">
        <route edges="B2C2 C2D2 D2D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg808" depart="1939.00">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg809" depart="1945.00">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg810" depart="1947.00">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg811" depart="1951.00">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg812" depart="1953.00">
        <route edges="E3E2 E2D2 D2D3 D3D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg813" depart="1954.00">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg814" depart="1957.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3C3"/>
    </vehicle>
    <vehicle id="bg815" depart="1961.00">
        <route edges="B4C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg816" depart="1964.00">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg817" depart="1966.00">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg818" depart="1966.00">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg819" depart="1969.00">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg820" depart="1970.00">
        <route edges="B4B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg821" depart="1970.00">
        <route edges="E0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg822" depart="1971.00">
        <route edges="C4B4 B4B3 B3B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg823" depart="1972.00">
        <route edges="A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg824" depart="1976.00">
        <route edges="A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg825" depart="1976.00">
        <route edges="D2C2 C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg826" depart="1977.00">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg827" depart="1979.00">
        <route edges="C2C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg828" depart="1983.00">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg829" depart="1984.00">
        <route edges="C4B4 B4B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg830" depart="1985.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg831" depart="1987.00">
        <route edges="D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg832" depart="1988.00">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg833" depart="1989.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg834" depart="1990.00">
        <route edges="E3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg835" depart="1991.00">
        <route edges="D4D3 D3D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg836" depart="1992.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg837" depart="1993.00">
        <route edges="B4B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg838" depart="1995.00">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg839" depart="1998.00">
        <route edges="C1C2 C2C3 C3C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg840" depart="2000.00">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg841" depart="2001.00">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="bg842" depart="2002.00">
        <route edges="E2D2 D2D3 D3D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg843" depart="2004.00">
        <route edges="C4D4 D4D3 D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg844" depart="2004.00">
        <route edges="E3E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg845" depart="2005.00">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg846" depart="2006.00">
        <route edges="A3A4 A4B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg847" depart="2015.00">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg848" depart="2019.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg849" depart="2019.00">
        <route edges="B1C1 C1D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg850" depart="2021.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg851" depart="2021.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg852" depart="2022.00">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg853" depart="2022.00">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg854" depart="2027.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg855" depart="2029.00">
        <route edges="B1C1 C1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg856" depart="2030.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg857" depart="2031.00">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg858" depart="2031.00">
        <route edges="D2D3 D3D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg859" depart="2033.00">
        <route edges="A1B1 B1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg860" depart="2033.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg861" depart="2034.00">
        <route edges="D3C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg862" depart="2037.00">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg863" depart="2038.00">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg864" depart="2038.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg865" depart="2038.00">
        <route edges="A3A2 A2B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg866" depart="2040.00">
        <route edges="C2C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg867" depart="2041.00">
        <route edges="D2D3 D3E3 E3E2 E2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg868" depart="2043.00">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg869" depart="2045.00">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg870" depart="2047.00">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg871" depart="2047.00">
        <route edges="C1C2 C2C3 C3C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg872" depart="2048.00">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg873" depart="2048.00">
        <route edges="E0E1 E1E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg874" depart="2048.00">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg875" depart="2053.00">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg876" depart="2054.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg877" depart="2055.00">
        <route edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg878" depart="2058.00">
        <route edges="D1D2 D2D3 D3D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg879" depart="2058.00">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg880" depart="2060.00">
        <route edges="D2D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg881" depart="2061.00">
        <route edges="A2B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg882" depart="2064.00">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg883" depart="2065.00">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg884" depart="2066.00">
        <route edges="D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg885" depart="2068.00">
        <route edges="A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg886" depart="2071.00">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg887" depart="2075.00">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg888" depart="2076.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg889" depart="2080.00">
        <route edges="E3D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg890" depart="2082.00">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg891" depart="2083.00">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg892" depart="2087.00">
        <route edges="C3C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg893" depart="2088.00">
        <route edges="E1E2 E2E3 E3E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg894" depart="2089.00">
        <route edges="E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg895" depart="2091.00">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg896" depart="2095.00">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg897" depart="2096.00">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg898" depart="2099.00">
        <route edges="B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg899" depart="2099.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg900" depart="2102.00">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4"/>
    </vehicle>
    <vehicle id="bg901" depart="2102.00">
        <route edges="D2C2 C2C3 C3C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg902" depart="2103.00">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="bg903" depart="2104.00">
        <route edges="D1C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg904" depart="2106.00">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg905" depart="2107.00">
        <route edges="A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg906" depart="2108.00">
        <route edges="B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg907" depart="2111.00">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg908" depart="2115.00">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg909" depart="2117.00">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg910" depart="2118.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg911" depart="2120.00">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg912" depart="2122.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg913" depart="2125.00">
        <route edges="E1E2 E2E3 E3D3 D3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg914" depart="2126.00">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg915" depart="2127.00">
        <route edges="B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg916" depart="2127.00">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg917" depart="2131.00">
        <route edges="C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg918" depart="2131.00">
        <route edges="C3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg919" depart="2133.00">
        <route edges="A3A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg920" depart="2134.00">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2"/>
    </vehicle>
    <vehicle id="bg921" depart="2140.00">
        <route edges="C4D4 D4D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg922" depart="2143.00">
        <route edges="A4A3 A3B3 B3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg923" depart="2148.00">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg924" depart="2150.00">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg925" depart="2153.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg926" depart="2155.00">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg927" depart="2155.00">
        <route edges="B3B2 B2B1 B1C1 C1D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg928" depart="2157.00">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg929" depart="2158.00">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg930" depart="2158.00">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg931" depart="2159.00">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg932" depart="2160.00">
        <route edges="E2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg933" depart="2163.00">
        <route edges="D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg934" depart="2168.00">
        <route edges="D4E4 E4E3 E3E2 E2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg935" depart="2172.00">
        <route edges="C3C4 C4B4 B4A4 A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg936" depart="2173.00">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg937" depart="2173.00">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg938" depart="2175.00">
        <route edges="D3C3 C3B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg939" depart="2175.00">
        <route edges="E4D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg940" depart="2177.00">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg941" depart="2181.00">
        <route edges="C4C3 C3C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg942" depart="2183.00">
        <route edges="D2D3 D3D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg943" depart="2184.00">
        <route edges="D4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg944" depart="2189.00">
        <route edges="B3B4 B4C4 C4C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg945" depart="2190.00">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg946" depart="2193.00">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg947" depart="2195.00">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg948" depart="2196.00">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg949" depart="2198.00">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg950" depart="2200.00">
        <route edges="C4B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg951" depart="2201.00">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg952" depart="2202.00">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg953" depart="2202.00">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg954" depart="2204.00">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg955" depart="2205.00">
        <route edges="D0D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg956" depart="2207.00">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg957" depart="2207.00">
        <route edges="E3E2 E2D2 D2D3 D3D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg958" depart="2210.00">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg959" depart="2212.00">
        <route edges="E2D2 D2D3 D3D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg960" depart="2213.00">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg961" depart="2213.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg962" depart="2214.00">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg963" depart="2218.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg964" depart="2219.00">
        <route edges="B4B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg965" depart="2219.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg966" depart="2221.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg967" depart="2230.00">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg968" depart="2231.00">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg969" depart="2235.00">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg970" depart="2235.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="bg971" depart="2237.00">
        <route edges="D3D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg972" depart="2237.00">
        <route edges="B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg973" depart="2238.00">
        <route edges="E3E2 E2D2 D2D3 D3D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg974" depart="2240.00">
        <route edges="D1C1 C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg975" depart="2241.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg976" depart="2242.00">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg977" depart="2246.00">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg978" depart="2250.00">
        <route edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg979" depart="2251.00">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    </vehicle>
    <vehicle id="bg980" depart="2256.00">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg981" depart="2256.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg982" depart="2259.00">
        <route edges="A4B4 B4B3 B3B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg983" depart="2265.00">
        <route edges="E2D2 D2C2 C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg984" depart="2269.00">
        <route edges="B2B3 B3B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg985" depart="2269.00">
        <route edges="B3C3 C3C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg986" depart="2270.00">
        <route edges="E2D2 D2C2 C2C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg987" depart="2273.00">
        <route edges="E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg988" depart="2275.00">
        <route edges="E3D3 D3C3 C3C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg989" depart="2277.00">
        <route edges="B2C2 C2D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg990" depart="2278.00">
        <route edges="B4B3 B3B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg991" depart="2279.00">
        <route edges="C1C2 C2C3 C3D3 D3D4"/>
    </vehicle>
    <vehicle id="bg992" depart="2282.00">
        <route edges="A3A2 A2B2 B2C2 C2C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg993" depart="2283.00">
        <route edges="E2E1 E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg994" depart="2285.00">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg995" depart="2289.00">
        <route edges="C2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg996" depart="2290.00">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg997" depart="2291.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg998" depart="2293.00">
        <route edges="C3C4 C4B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg999" depart="2297.00">
        <route edges="E1E0 E0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1000" depart="2298.00">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1001" depart="2300.00">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1002" depart="2301.00">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1003" depart="2302.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg1004" depart="2304.00">
        <route edges="C4D4 D4D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1005" depart="2306.00">
        <route edges="A2B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1006" depart="2311.00">
        <route edges="E3D3 D3D2 D2D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1007" depart="2314.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1008" depart="2315.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1009" depart="2317.00">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg1010" depart="2317.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg1011" depart="2323.00">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1012" depart="2325.00">
        <route edges="A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1013" depart="2327.00">
        <route edges="E0E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1014" depart="2328.00">
        <route edges="D4D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1015" depart="2329.00">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1016" depart="2329.00">
        <route edges="E2E1 E1D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1017" depart="2338.00">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1018" depart="2339.00">
        <route edges="B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1019" depart="2339.00">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg1020" depart="2340.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1021" depart="2341.00">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1022" depart="2341.00">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1023" depart="2342.00">
        <route edges="B1B2 B2C2 C2C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg1024" depart="2347.00">
        <route edges="D2E2 E2E3 E3D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1025" depart="2348.00">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg1026" depart="2348.00">
        <route edges="E4D4 D4C4 C4B4 B4B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1027" depart="2349.00">
        <route edges="D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1028" depart="2354.00">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4"/>
    </vehicle>
    <vehicle id="bg1029" depart="2354.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1030" depart="2358.00">
        <route edges="B1B2 B2B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1031" depart="2359.00">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1032" depart="2359.00">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1033" depart="2360.00">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1034" depart="2361.00">
        <route edges="B1A1 A1A2 A2B2 B2B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1035" depart="2365.00">
        <route edges="B3B2 B2B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1036" depart="2366.00">
        <route edges="C2B2 B2B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1037" depart="2366.00">
        <route edges="C4C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1038" depart="2367.00">
        <route edges="C0C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1039" depart="2367.00">
        <route edges="B3B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1040" depart="2369.00">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1041" depart="2372.00">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1042" depart="2375.00">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1043" depart="2377.00">
        <route edges="A4B4 B4B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1044" depart="2379.00">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1045" depart="2379.00">
        <route edges="B0B1 B1B2 B2C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1046" depart="2379.00">
        <route edges="A4B4 B4B3 B3B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1047" depart="2380.00">
        <route edges="C3C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg1048" depart="2382.00">
        <route edges="D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1049" depart="2382.00">
        <route edges="D0D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1050" depart="2382.00">
        <route edges="D0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1051" depart="2385.00">
        <route edges="E2E3 E3D3 D3C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1052" depart="2386.00">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1053" depart="2386.00">
        <route edges="A2A3 A3B3 B3B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1054" depart="2387.00">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1055" depart="2387.00">
        <route edges="D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1056" depart="2389.00">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg1057" depart="2390.00">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1058" depart="2391.00">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1059" depart="2391.00">
        <route edges="C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1060" depart="2391.00">
        <route edges="D0D1 D1D2 D2C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1061" depart="2392.00">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1062" depart="2393.00">
        <route edges="C1C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1063" depart="2398.00">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg1064" depart="2399.00">
        <route edges="B1C1 C1D1 D1D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg1065" depart="2403.00">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg1066" depart="2404.00">
        <route edges="E4D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1067" depart="2405.00">
        <route edges="D3E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1068" depart="2412.00">
        <route edges="C1D1 D1D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg1069" depart="2417.00">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1070" depart="2418.00">
        <route edges="A2B2 B2C2 C2C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1071" depart="2419.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1072" depart="2420.00">
        <route edges="D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1073" depart="2421.00">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1074" depart="2423.00">
        <route edges="E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1075" depart="2424.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1076" depart="2426.00">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1077" depart="2427.00">
        <route edges="C2D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1078" depart="2430.00">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1079" depart="2439.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1080" depart="2440.00">
        <route edges="D3D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1081" depart="2441.00">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1082" depart="2442.00">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1083" depart="2443.00">
        <route edges="C2C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1084" depart="2443.00">
        <route edges="E3E4 E4D4 D4C4 C4C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1085" depart="2444.00">
        <route edges="C3C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1086" depart="2445.00">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1087" depart="2445.00">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1088" depart="2449.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1089" depart="2452.00">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1090" depart="2453.00">
        <route edges="A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1091" depart="2455.00">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg1092" depart="2460.00">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1093" depart="2463.00">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1094" depart="2465.00">
        <route edges="D4D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1095" depart="2473.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1096" depart="2475.00">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1097" depart="2482.00">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1098" depart="2482.00">
        <route edges="B2C2 C2C3 C3C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1099" depart="2483.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1100" depart="2488.00">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1101" depart="2491.00">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1102" depart="2496.00">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1103" depart="2497.00">
        <route edges="C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1104" depart="2499.00">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1105" depart="2502.00">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1106" depart="2504.00">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1107" depart="2506.00">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1108" depart="2506.00">
        <route edges="D3E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1109" depart="2508.00">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1110" depart="2511.00">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1111" depart="2519.00">
        <route edges="C1B1 B1B2 B2C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg1112" depart="2526.00">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1113" depart="2528.00">
        <route edges="C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1114" depart="2535.00">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1115" depart="2535.00">
        <route edges="A4B4 B4B3 B3B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1116" depart="2536.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1117" depart="2537.00">
        <route edges="A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1118" depart="2544.00">
        <route edges="C1C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1119" depart="2547.00">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1120" depart="2547.00">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1121" depart="2551.00">
        <route edges="D0E0 E0E1 E1E2 E2D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1122" depart="2553.00">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg1123" depart="2562.00">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1124" depart="2563.00">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1125" depart="2567.00">
        <route edges="C3D3 D3D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1126" depart="2576.00">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1127" depart="2579.00">
        <route edges="B2B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1128" depart="2582.00">
        <route edges="D3D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1129" depart="2586.00">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1130" depart="2595.00">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1131" depart="2597.00">
        <route edges="C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1132" depart="2598.00">
        <route edges="B0B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1133" depart="2599.00">
        <route edges="B1C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg1134" depart="2601.00">
        <route edges="A1A2 A2A3 A3B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1135" depart="2601.00">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4"/>
    </vehicle>
    <vehicle id="bg1136" depart="2603.00">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1137" depart="2606.00">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1138" depart="2607.00">
        <route edges="C4C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1139" depart="2610.00">
        <route edges="B2A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1140" depart="2612.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1141" depart="2613.00">
        <route edges="E2D2 D2C2 C2B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1142" depart="2620.00">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg1143" depart="2620.00">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1144" depart="2625.00">
        <route edges="C3C4 C4B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1145" depart="2628.00">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1146" depart="2632.00">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1147" depart="2635.00">
        <route edges="A1B1 B1B2 B2B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1148" depart="2636.00">
        <route edges="A3A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1149" depart="2638.00">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1150" depart="2641.00">
        <route edges="B2A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1151" depart="2642.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1152" depart="2644.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1153" depart="2644.00">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1154" depart="2649.00">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1155" depart="2650.00">
        <route edges="C0C1 C1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1156" depart="2656.00">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2E1"/>
    </vehicle>
    <vehicle id="bg1157" depart="2656.00">
        <route edges="C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1158" depart="2657.00">
        <route edges="A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1159" depart="2659.00">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1160" depart="2662.00">
        <route edges="A1A2 A2A3 A3B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1161" depart="2662.00">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg1162" depart="2668.00">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1163" depart="2668.00">
        <route edges="D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1164" depart="2670.00">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg1165" depart="2671.00">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1166" depart="2672.00">
        <route edges="C0C1 C1D1 D1E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1167" depart="2673.00">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg1168" depart="2675.00">
        <route edges="B2B1 B1A1 A1A2 A2B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1169" depart="2679.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1170" depart="2683.00">
        <route edges="D1D2 D2D3 D3D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1171" depart="2683.00">
        <route edges="C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1172" depart="2689.00">
        <route edges="C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1173" depart="2690.00">
        <route edges="E1D1 D1C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1174" depart="2692.00">
        <route edges="B1B0 B0A0 A0A1 A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1175" depart="2693.00">
        <route edges="C4B4 B4B3 B3C3 C3C4 C4D4 D4E4"/>
    </vehicle>
    <vehicle id="bg1176" depart="2702.00">
        <route edges="D2E2 E2E1 E1D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1177" depart="2706.00">
        <route edges="D2D3 D3D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1178" depart="2706.00">
        <route edges="A0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1179" depart="2706.00">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1180" depart="2707.00">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1181" depart="2715.00">
        <route edges="A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1182" depart="2720.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg1183" depart="2725.00">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1184" depart="2730.00">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1185" depart="2734.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1186" depart="2736.00">
        <route edges="D2E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1187" depart="2746.00">
        <route edges="C4B4 B4B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1188" depart="2751.00">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1189" depart="2754.00">
        <route edges="C4B4 B4B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1190" depart="2759.00">
        <route edges="D3C3 C3B3 B3B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1191" depart="2762.00">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1192" depart="2763.00">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1193" depart="2766.00">
        <route edges="E1E0 E0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1194" depart="2767.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1195" depart="2768.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1196" depart="2778.00">
        <route edges="A2B2 B2C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1197" depart="2779.00">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1198" depart="2781.00">
        <route edges="C4C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1199" depart="2782.00">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1200" depart="2786.00">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1201" depart="2786.00">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1202" depart="2788.00">
        <route edges="C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1203" depart="2789.00">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1204" depart="2790.00">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1205" depart="2791.00">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1206" depart="2794.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1207" depart="2797.00">
        <route edges="D0D1 D1D2 D2E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1208" depart="2800.00">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1209" depart="2812.00">
        <route edges="B2B3 B3C3 C3C2 C2D2 D2E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1210" depart="2817.00">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1211" depart="2819.00">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg1212" depart="2825.00">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1213" depart="2826.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg1214" depart="2833.00">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1215" depart="2833.00">
        <route edges="D3E3 E3E2 E2E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1216" depart="2836.00">
        <route edges="D1E1 E1E2 E2E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1217" depart="2837.00">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1218" depart="2842.00">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1219" depart="2844.00">
        <route edges="E4E3 E3E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg1220" depart="2851.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1221" depart="2854.00">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1222" depart="2864.00">
        <route edges="C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1223" depart="2872.00">
        <route edges="A0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1224" depart="2873.00">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1225" depart="2885.00">
        <route edges="C2C1 C1D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1226" depart="2887.00">
        <route edges="E0D0 D0C0 C0C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1227" depart="2888.00">
        <route edges="E4E3 E3D3 D3C3 C3C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1228" depart="2888.00">
        <route edges="D2C2 C2C3 C3D3 D3D4 D4C4"/>
    </vehicle>
    <vehicle id="bg1229" depart="2893.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1230" depart="2894.00">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4C3"/>
    </vehicle>
    <vehicle id="bg1231" depart="2895.00">
        <route edges="E1E2 E2E3 E3D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1232" depart="2896.00">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1233" depart="2898.00">
        <route edges="D3E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1234" depart="2901.00">
        <route edges="D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1235" depart="2905.00">
        <route edges="E0E1 E1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1236" depart="2911.00">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1237" depart="2913.00">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1238" depart="2913.00">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1239" depart="2913.00">
        <route edges="D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1240" depart="2925.00">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1241" depart="2929.00">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1242" depart="2935.00">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1243" depart="2937.00">
        <route edges="E2E3 E3D3 D3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1244" depart="2938.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1245" depart="2941.00">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1246" depart="2941.00">
        <route edges="B3C3 C3C2 C2C1 C1D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg1247" depart="2942.00">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1248" depart="2953.00">
        <route edges="D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1249" depart="2955.00">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1250" depart="2956.00">
        <route edges="A1A2 A2A3 A3B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1251" depart="2961.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1252" depart="2961.00">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1253" depart="2965.00">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1254" depart="2968.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1255" depart="2972.00">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1256" depart="2974.00">
        <route edges="B2B1 B1C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1257" depart="2979.00">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg1258" depart="2981.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1259" depart="2998.00">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1260" depart="2999.00">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1261" depart="3001.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1262" depart="3002.00">
        <route edges="C3C4 C4B4 B4B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1263" depart="3002.00">
        <route edges="E1E0 E0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1264" depart="3014.00">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1265" depart="3020.00">
        <route edges="B4C4 C4C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1266" depart="3020.00">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1267" depart="3021.00">
        <route edges="E2D2 D2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1268" depart="3021.00">
        <route edges="A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1269" depart="3022.00">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1270" depart="3024.00">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1271" depart="3025.00">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4B3"/>
    </vehicle>
    <vehicle id="bg1272" depart="3029.00">
        <route edges="E1E0 E0D0 D0D1 D1E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1273" depart="3029.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1274" depart="3030.00">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1275" depart="3031.00">
        <route edges="C4C3 C3C2 C2D2 D2E2 E2E1 E1D1"/>
    </vehicle>
    <vehicle id="bg1276" depart="3037.00">
        <route edges="D1D2 D2D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1277" depart="3039.00">
        <route edges="C3D3 D3D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1278" depart="3046.00">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1279" depart="3051.00">
        <route edges="C1B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg1280" depart="3069.00">
        <route edges="E4E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1281" depart="3071.00">
        <route edges="C4B4 B4B3 B3C3 C3D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1282" depart="3077.00">
        <route edges="E3D3 D3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1283" depart="3079.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1284" depart="3081.00">
        <route edges="C0D0 D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1285" depart="3096.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg1286" depart="3097.00">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1287" depart="3099.00">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1288" depart="3100.00">
        <route edges="E4E3 E3D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1289" depart="3101.00">
        <route edges="B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1290" depart="3107.00">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg1291" depart="3110.00">
        <route edges="D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1292" depart="3115.00">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1293" depart="3117.00">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1E0 E0D0"/>
    </vehicle>
    <vehicle id="bg1294" depart="3126.00">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4B4"/>
    </vehicle>
    <vehicle id="bg1295" depart="3128.00">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1296" depart="3129.00">
        <route edges="A4A3 A3A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1297" depart="3131.00">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4"/>
    </vehicle>
    <vehicle id="bg1298" depart="3136.00">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1299" depart="3138.00">
        <route edges="E0E1 E1D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1300" depart="3139.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3B4"/>
    </vehicle>
    <vehicle id="bg1301" depart="3142.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1302" depart="3155.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3D3"/>
    </vehicle>
    <vehicle id="bg1303" depart="3159.00">
        <route edges="C1D1 D1D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1304" depart="3160.00">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1305" depart="3162.00">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1306" depart="3168.00">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1307" depart="3169.00">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1308" depart="3170.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1309" depart="3170.00">
        <route edges="E3E4 E4D4 D4C4 C4C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1310" depart="3172.00">
        <route edges="C1C2 C2C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg1311" depart="3176.00">
        <route edges="A2B2 B2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1312" depart="3182.00">
        <route edges="E3E2 E2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1313" depart="3183.00">
        <route edges="E2E3 E3D3 D3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1314" depart="3187.00">
        <route edges="B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1315" depart="3193.00">
        <route edges="B2B3 B3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg1316" depart="3200.00">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1317" depart="3209.00">
        <route edges="E2E1 E1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1318" depart="3213.00">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1319" depart="3214.00">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg1320" depart="3216.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1321" depart="3225.00">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4E3"/>
    </vehicle>
    <vehicle id="bg1322" depart="3226.00">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1323" depart="3232.00">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1324" depart="3233.00">
        <route edges="A0A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1325" depart="3243.00">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    </vehicle>
    <vehicle id="bg1326" depart="3245.00">
        <route edges="A4A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1327" depart="3251.00">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1E1 E1E2"/>
    </vehicle>
    <vehicle id="bg1328" depart="3274.00">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1329" depart="3279.00">
        <route edges="A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg1330" depart="3281.00">
        <route edges="B3A3 A3A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1331" depart="3297.00">
        <route edges="B0B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1332" depart="3298.00">
        <route edges="C3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1333" depart="3304.00">
        <route edges="B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1334" depart="3308.00">
        <route edges="C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1335" depart="3314.00">
        <route edges="C4B4 B4B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1336" depart="3318.00">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1337" depart="3319.00">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1338" depart="3322.00">
        <route edges="E0E1 E1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1339" depart="3325.00">
        <route edges="A4B4 B4B3 B3B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1340" depart="3332.00">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1341" depart="3333.00">
        <route edges="C2C1 C1D1 D1D2 D2E2 E2E1"/>
    </vehicle>
    <vehicle id="bg1342" depart="3346.00">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1343" depart="3349.00">
        <route edges="B1A1 A1A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1344" depart="3361.00">
        <route edges="B3B4 B4C4 C4C3 C3D3 D3E3 E3E4 E4D4"/>
    </vehicle>
    <vehicle id="bg1345" depart="3369.00">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1346" depart="3375.00">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1347" depart="3382.00">
        <route edges="D3C3 C3B3 B3B4 B4A4 A4A3"/>
    </vehicle>
    <vehicle id="bg1348" depart="3389.00">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1349" depart="3389.00">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1350" depart="3393.00">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4"/>
    </vehicle>
    <vehicle id="bg1351" depart="3402.00">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3B4 B4C4"/>
    </vehicle>
    <vehicle id="bg1352" depart="3404.00">
        <route edges="D3D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1353" depart="3414.00">
        <route edges="A0B0 B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1354" depart="3423.00">
        <route edges="C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1355" depart="3424.00">
        <route edges="A3A4 A4B4 B4B3 B3C3 C3C4"/>
    </vehicle>
    <vehicle id="bg1356" depart="3428.00">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1357" depart="3431.00">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1358" depart="3432.00">
        <route edges="B3C3 C3C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1359" depart="3441.00">
        <route edges="E1E0 E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1360" depart="3443.00">
        <route edges="D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1361" depart="3447.00">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4D3"/>
    </vehicle>
    <vehicle id="bg1362" depart="3449.00">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1D0 D0E0 E0E1"/>
    </vehicle>
    <vehicle id="bg1363" depart="3450.00">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3B4"/>
    </vehicle>
    <vehicle id="bg1364" depart="3456.00">
        <route edges="C3C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1365" depart="3473.00">
        <route edges="A4A3 A3A2 A2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1366" depart="3475.00">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1367" depart="3475.00">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1368" depart="3476.00">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1369" depart="3483.00">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4"/>
    </vehicle>
    <vehicle id="bg1370" depart="3485.00">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2"/>
    </vehicle>
    <vehicle id="bg1371" depart="3488.00">
        <route edges="E1D1 D1C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1372" depart="3491.00">
        <route edges="E3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1373" depart="3496.00">
        <route edges="C2D2 D2D3 D3E3 E3E2"/>
    </vehicle>
    <vehicle id="bg1374" depart="3506.00">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1375" depart="3509.00">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1376" depart="3514.00">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3"/>
    </vehicle>
    <vehicle id="bg1377" depart="3516.00">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2E2 E2E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1378" depart="3522.00">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3D4 D4E4"/>
    </vehicle>
    <vehicle id="bg1379" depart="3526.00">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2A2 A2A3 A3A4 A4B4"/>
    </vehicle>
    <vehicle id="bg1380" depart="3529.00">
        <route edges="A0A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1381" depart="3532.00">
        <route edges="C0C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1382" depart="3534.00">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1383" depart="3539.00">
        <route edges="E0E1 E1E2"/>
    </vehicle>
    <vehicle id="bg1384" depart="3547.00">
        <route edges="E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1385" depart="3549.00">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1386" depart="3550.00">
        <route edges="E0D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1387" depart="3572.00">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1388" depart="3579.00">
        <route edges="B1A1 A1A2 A2B2 B2B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg1389" depart="3581.00">
        <route edges="E3D3 D3D2 D2D1 D1E1 E1E0"/>
    </vehicle>
    <vehicle id="bg1390" depart="3594.00">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1391" depart="3595.00">
        <route edges="E2E1 E1D1 D1C1 C1C2"/>
    </vehicle>
</routes>
