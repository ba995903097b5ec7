<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T15:26:39.677847+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.length value="350"/>
        <grid.x-number value="10"/>
        <grid.y-number value="10"/>
    </grid_network>

    <output>
        <output-file value="/work/main/networks/.main.net.xml.g8qh6vmk.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="13.89"/>
        <default.junctions.type value="traffic_light"/>
    </building_defaults>

    <tls_building>
        <tls.default-type value="actuated"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <random_number>
        <seed value="0"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,3150.00,3150.00" origBoundary="0.00,0.00,3150.00,3150.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.08" length="7.74" shape="-1.60,3.20 -1.30,1.10 -0.40,-0.40 1.10,-1.30 3.20,-1.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="3.90" length="2.58" shape="3.20,1.60 2.50,1.70 2.00,2.00 1.70,2.50 1.60,3.20"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,357.20 -1.60,342.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,357.20 -1.05,353.35 -0.96,353.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,353.20 0.60,350.60 3.35,348.95 7.20,348.40"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="6.51" length="9.03" shape="7.20,351.60 4.75,351.95 3.00,353.00 1.95,354.75 1.60,357.20"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="8.00" length="14.19" shape="7.20,351.60 3.35,351.05 0.60,349.40 -1.05,346.65 -1.60,342.80"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="1.60,342.80 1.95,345.25 3.00,347.00 4.75,348.05 7.20,348.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="14.40" shape="1.60,342.80 1.60,357.20"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,707.20 -1.60,692.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,707.20 -1.05,703.35 -0.96,703.20"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,703.20 0.60,700.60 3.35,698.95 7.20,698.40"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="6.51" length="9.03" shape="7.20,701.60 4.75,701.95 3.00,703.00 1.95,704.75 1.60,707.20"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="8.00" length="14.19" shape="7.20,701.60 3.35,701.05 0.60,699.40 -1.05,696.65 -1.60,692.80"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="1.60,692.80 1.95,695.25 3.00,697.00 4.75,698.05 7.20,698.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="14.40" shape="1.60,692.80 1.60,707.20"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,1057.20 -1.60,1042.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,1057.20 -1.05,1053.35 -0.96,1053.20"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,1053.20 0.60,1050.60 3.35,1048.95 7.20,1048.40"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="6.51" length="9.03" shape="7.20,1051.60 4.75,1051.95 3.00,1053.00 1.95,1054.75 1.60,1057.20"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="8.00" length="14.19" shape="7.20,1051.60 3.35,1051.05 0.60,1049.40 -1.05,1046.65 -1.60,1042.80"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="6.51" length="9.03" shape="1.60,1042.80 1.95,1045.25 3.00,1047.00 4.75,1048.05 7.20,1048.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="13.89" length="14.40" shape="1.60,1042.80 1.60,1057.20"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,1407.20 -1.60,1392.80"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,1407.20 -1.05,1403.35 -0.96,1403.20"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,1403.20 0.60,1400.60 3.35,1398.95 7.20,1398.40"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="6.51" length="9.03" shape="7.20,1401.60 4.75,1401.95 3.00,1403.00 1.95,1404.75 1.60,1407.20"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="8.00" length="14.19" shape="7.20,1401.60 3.35,1401.05 0.60,1399.40 -1.05,1396.65 -1.60,1392.80"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="6.51" length="9.03" shape="1.60,1392.80 1.95,1395.25 3.00,1397.00 4.75,1398.05 7.20,1398.40"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="13.89" length="14.40" shape="1.60,1392.80 1.60,1407.20"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,1757.20 -1.60,1742.80"/>
    </edge>
    <edge id=":A5_1" function="internal">
        <lane id=":A5_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,1757.20 -1.05,1753.35 -0.96,1753.20"/>
    </edge>
    <edge id=":A5_6" function="internal">
        <lane id=":A5_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,1753.20 0.60,1750.60 3.35,1748.95 7.20,1748.40"/>
    </edge>
    <edge id=":A5_2" function="internal">
        <lane id=":A5_2_0" index="0" speed="6.51" length="9.03" shape="7.20,1751.60 4.75,1751.95 3.00,1753.00 1.95,1754.75 1.60,1757.20"/>
    </edge>
    <edge id=":A5_3" function="internal">
        <lane id=":A5_3_0" index="0" speed="8.00" length="14.19" shape="7.20,1751.60 3.35,1751.05 0.60,1749.40 -1.05,1746.65 -1.60,1742.80"/>
    </edge>
    <edge id=":A5_4" function="internal">
        <lane id=":A5_4_0" index="0" speed="6.51" length="9.03" shape="1.60,1742.80 1.95,1745.25 3.00,1747.00 4.75,1748.05 7.20,1748.40"/>
    </edge>
    <edge id=":A5_5" function="internal">
        <lane id=":A5_5_0" index="0" speed="13.89" length="14.40" shape="1.60,1742.80 1.60,1757.20"/>
    </edge>
    <edge id=":A6_0" function="internal">
        <lane id=":A6_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,2107.20 -1.60,2092.80"/>
    </edge>
    <edge id=":A6_1" function="internal">
        <lane id=":A6_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,2107.20 -1.05,2103.35 -0.96,2103.20"/>
    </edge>
    <edge id=":A6_6" function="internal">
        <lane id=":A6_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,2103.20 0.60,2100.60 3.35,2098.95 7.20,2098.40"/>
    </edge>
    <edge id=":A6_2" function="internal">
        <lane id=":A6_2_0" index="0" speed="6.51" length="9.03" shape="7.20,2101.60 4.75,2101.95 3.00,2103.00 1.95,2104.75 1.60,2107.20"/>
    </edge>
    <edge id=":A6_3" function="internal">
        <lane id=":A6_3_0" index="0" speed="8.00" length="14.19" shape="7.20,2101.60 3.35,2101.05 0.60,2099.40 -1.05,2096.65 -1.60,2092.80"/>
    </edge>
    <edge id=":A6_4" function="internal">
        <lane id=":A6_4_0" index="0" speed="6.51" length="9.03" shape="1.60,2092.80 1.95,2095.25 3.00,2097.00 4.75,2098.05 7.20,2098.40"/>
    </edge>
    <edge id=":A6_5" function="internal">
        <lane id=":A6_5_0" index="0" speed="13.89" length="14.40" shape="1.60,2092.80 1.60,2107.20"/>
    </edge>
    <edge id=":A7_0" function="internal">
        <lane id=":A7_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,2457.20 -1.60,2442.80"/>
    </edge>
    <edge id=":A7_1" function="internal">
        <lane id=":A7_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,2457.20 -1.05,2453.35 -0.96,2453.20"/>
    </edge>
    <edge id=":A7_6" function="internal">
        <lane id=":A7_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,2453.20 0.60,2450.60 3.35,2448.95 7.20,2448.40"/>
    </edge>
    <edge id=":A7_2" function="internal">
        <lane id=":A7_2_0" index="0" speed="6.51" length="9.03" shape="7.20,2451.60 4.75,2451.95 3.00,2453.00 1.95,2454.75 1.60,2457.20"/>
    </edge>
    <edge id=":A7_3" function="internal">
        <lane id=":A7_3_0" index="0" speed="8.00" length="14.19" shape="7.20,2451.60 3.35,2451.05 0.60,2449.40 -1.05,2446.65 -1.60,2442.80"/>
    </edge>
    <edge id=":A7_4" function="internal">
        <lane id=":A7_4_0" index="0" speed="6.51" length="9.03" shape="1.60,2442.80 1.95,2445.25 3.00,2447.00 4.75,2448.05 7.20,2448.40"/>
    </edge>
    <edge id=":A7_5" function="internal">
        <lane id=":A7_5_0" index="0" speed="13.89" length="14.40" shape="1.60,2442.80 1.60,2457.20"/>
    </edge>
    <edge id=":A8_0" function="internal">
        <lane id=":A8_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,2807.20 -1.60,2792.80"/>
    </edge>
    <edge id=":A8_1" function="internal">
        <lane id=":A8_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,2807.20 -1.05,2803.35 -0.96,2803.20"/>
    </edge>
    <edge id=":A8_6" function="internal">
        <lane id=":A8_6_0" index="0" speed="8.00" length="10.13" shape="-0.96,2803.20 0.60,2800.60 3.35,2798.95 7.20,2798.40"/>
    </edge>
    <edge id=":A8_2" function="internal">
        <lane id=":A8_2_0" index="0" speed="6.51" length="9.03" shape="7.20,2801.60 4.75,2801.95 3.00,2803.00 1.95,2804.75 1.60,2807.20"/>
    </edge>
    <edge id=":A8_3" function="internal">
        <lane id=":A8_3_0" index="0" speed="8.00" length="14.19" shape="7.20,2801.60 3.35,2801.05 0.60,2799.40 -1.05,2796.65 -1.60,2792.80"/>
    </edge>
    <edge id=":A8_4" function="internal">
        <lane id=":A8_4_0" index="0" speed="6.51" length="9.03" shape="1.60,2792.80 1.95,2795.25 3.00,2797.00 4.75,2798.05 7.20,2798.40"/>
    </edge>
    <edge id=":A8_5" function="internal">
        <lane id=":A8_5_0" index="0" speed="13.89" length="14.40" shape="1.60,2792.80 1.60,2807.20"/>
    </edge>
    <edge id=":A9_0" function="internal">
        <lane id=":A9_0_0" index="0" speed="6.08" length="7.74" shape="3.20,3151.60 1.10,3151.30 -0.40,3150.40 -1.30,3148.90 -1.60,3146.80"/>
    </edge>
    <edge id=":A9_1" function="internal">
        <lane id=":A9_1_0" index="0" speed="3.90" length="2.58" shape="1.60,3146.80 1.70,3147.50 2.00,3148.00 2.50,3148.30 3.20,3148.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="348.40,7.20 348.05,4.75 347.00,3.00 345.25,1.95 342.80,1.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="8.00" length="14.19" shape="348.40,7.20 348.95,3.35 350.60,0.60 353.35,-1.05 357.20,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.51" length="9.03" shape="357.20,1.60 354.75,1.95 353.00,3.00 351.95,4.75 351.60,7.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.89" length="14.40" shape="357.20,1.60 342.80,1.60"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="14.40" shape="342.80,-1.60 357.20,-1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.00" length="4.07" shape="342.80,-1.60 346.65,-1.05 346.80,-0.96"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="8.00" length="10.13" shape="346.80,-0.96 349.40,0.60 351.05,3.35 351.60,7.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="348.40,357.20 348.05,354.75 347.00,353.00 345.25,351.95 342.80,351.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="14.40" shape="348.40,357.20 348.40,342.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.00" length="4.07" shape="348.40,357.20 348.95,353.35 349.04,353.20"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="8.00" length="10.13" shape="349.04,353.20 350.60,350.60 353.35,348.95 357.20,348.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.51" length="9.03" shape="357.20,351.60 354.75,351.95 353.00,353.00 351.95,354.75 351.60,357.20"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="13.89" length="14.40" shape="357.20,351.60 342.80,351.60"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.00" length="4.07" shape="357.20,351.60 353.35,351.05 353.20,350.96"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.00" length="10.13" shape="353.20,350.96 350.60,349.40 348.95,346.65 348.40,342.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.51" length="9.03" shape="351.60,342.80 351.95,345.25 353.00,347.00 354.75,348.05 357.20,348.40"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="14.40" shape="351.60,342.80 351.60,357.20"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.00" length="4.07" shape="351.60,342.80 351.05,346.65 350.96,346.80"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="8.00" length="10.13" shape="350.96,346.80 349.40,349.40 346.65,351.05 342.80,351.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="6.51" length="9.03" shape="342.80,348.40 345.25,348.05 347.00,347.00 348.05,345.25 348.40,342.80"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="13.89" length="14.40" shape="342.80,348.40 357.20,348.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="8.00" length="4.07" shape="342.80,348.40 346.65,348.95 346.80,349.04"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="8.00" length="10.13" shape="346.80,349.04 349.40,350.60 351.05,353.35 351.60,357.20"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="348.40,707.20 348.05,704.75 347.00,703.00 345.25,701.95 342.80,701.60"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="14.40" shape="348.40,707.20 348.40,692.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.00" length="4.07" shape="348.40,707.20 348.95,703.35 349.04,703.20"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="8.00" length="10.13" shape="349.04,703.20 350.60,700.60 353.35,698.95 357.20,698.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.51" length="9.03" shape="357.20,701.60 354.75,701.95 353.00,703.00 351.95,704.75 351.60,707.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="13.89" length="14.40" shape="357.20,701.60 342.80,701.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="8.00" length="4.07" shape="357.20,701.60 353.35,701.05 353.20,700.96"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="8.00" length="10.13" shape="353.20,700.96 350.60,699.40 348.95,696.65 348.40,692.80"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.51" length="9.03" shape="351.60,692.80 351.95,695.25 353.00,697.00 354.75,698.05 357.20,698.40"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="14.40" shape="351.60,692.80 351.60,707.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.00" length="4.07" shape="351.60,692.80 351.05,696.65 350.96,696.80"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="8.00" length="10.13" shape="350.96,696.80 349.40,699.40 346.65,701.05 342.80,701.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="6.51" length="9.03" shape="342.80,698.40 345.25,698.05 347.00,697.00 348.05,695.25 348.40,692.80"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="13.89" length="14.40" shape="342.80,698.40 357.20,698.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="8.00" length="4.07" shape="342.80,698.40 346.65,698.95 346.80,699.04"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="8.00" length="10.13" shape="346.80,699.04 349.40,700.60 351.05,703.35 351.60,707.20"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="348.40,1057.20 348.05,1054.75 347.00,1053.00 345.25,1051.95 342.80,1051.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="14.40" shape="348.40,1057.20 348.40,1042.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.00" length="4.07" shape="348.40,1057.20 348.95,1053.35 349.04,1053.20"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="8.00" length="10.13" shape="349.04,1053.20 350.60,1050.60 353.35,1048.95 357.20,1048.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.51" length="9.03" shape="357.20,1051.60 354.75,1051.95 353.00,1053.00 351.95,1054.75 351.60,1057.20"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.89" length="14.40" shape="357.20,1051.60 342.80,1051.60"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="8.00" length="4.07" shape="357.20,1051.60 353.35,1051.05 353.20,1050.96"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="8.00" length="10.13" shape="353.20,1050.96 350.60,1049.40 348.95,1046.65 348.40,1042.80"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.51" length="9.03" shape="351.60,1042.80 351.95,1045.25 353.00,1047.00 354.75,1048.05 357.20,1048.40"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="13.89" length="14.40" shape="351.60,1042.80 351.60,1057.20"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.00" length="4.07" shape="351.60,1042.80 351.05,1046.65 350.96,1046.80"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="8.00" length="10.13" shape="350.96,1046.80 349.40,1049.40 346.65,1051.05 342.80,1051.60"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="6.51" length="9.03" shape="342.80,1048.40 345.25,1048.05 347.00,1047.00 348.05,1045.25 348.40,1042.80"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.89" length="14.40" shape="342.80,1048.40 357.20,1048.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="8.00" length="4.07" shape="342.80,1048.40 346.65,1048.95 346.80,1049.04"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="8.00" length="10.13" shape="346.80,1049.04 349.40,1050.60 351.05,1053.35 351.60,1057.20"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" shape="348.40,1407.20 348.05,1404.75 347.00,1403.00 345.25,1401.95 342.80,1401.60"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="14.40" shape="348.40,1407.20 348.40,1392.80"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="8.00" length="4.07" shape="348.40,1407.20 348.95,1403.35 349.04,1403.20"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="8.00" length="10.13" shape="349.04,1403.20 350.60,1400.60 353.35,1398.95 357.20,1398.40"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="6.51" length="9.03" shape="357.20,1401.60 354.75,1401.95 353.00,1403.00 351.95,1404.75 351.60,1407.20"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="13.89" length="14.40" shape="357.20,1401.60 342.80,1401.60"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="8.00" length="4.07" shape="357.20,1401.60 353.35,1401.05 353.20,1400.96"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="8.00" length="10.13" shape="353.20,1400.96 350.60,1399.40 348.95,1396.65 348.40,1392.80"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="6.51" length="9.03" shape="351.60,1392.80 351.95,1395.25 353.00,1397.00 354.75,1398.05 357.20,1398.40"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="13.89" length="14.40" shape="351.60,1392.80 351.60,1407.20"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.00" length="4.07" shape="351.60,1392.80 351.05,1396.65 350.96,1396.80"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="8.00" length="10.13" shape="350.96,1396.80 349.40,1399.40 346.65,1401.05 342.80,1401.60"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="6.51" length="9.03" shape="342.80,1398.40 345.25,1398.05 347.00,1397.00 348.05,1395.25 348.40,1392.80"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.89" length="14.40" shape="342.80,1398.40 357.20,1398.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="8.00" length="4.07" shape="342.80,1398.40 346.65,1398.95 346.80,1399.04"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="8.00" length="10.13" shape="346.80,1399.04 349.40,1400.60 351.05,1403.35 351.60,1407.20"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.51" length="9.03" shape="348.40,1757.20 348.05,1754.75 347.00,1753.00 345.25,1751.95 342.80,1751.60"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.89" length="14.40" shape="348.40,1757.20 348.40,1742.80"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="8.00" length="4.07" shape="348.40,1757.20 348.95,1753.35 349.04,1753.20"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="8.00" length="10.13" shape="349.04,1753.20 350.60,1750.60 353.35,1748.95 357.20,1748.40"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="6.51" length="9.03" shape="357.20,1751.60 354.75,1751.95 353.00,1753.00 351.95,1754.75 351.60,1757.20"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="13.89" length="14.40" shape="357.20,1751.60 342.80,1751.60"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="8.00" length="4.07" shape="357.20,1751.60 353.35,1751.05 353.20,1750.96"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="8.00" length="10.13" shape="353.20,1750.96 350.60,1749.40 348.95,1746.65 348.40,1742.80"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="6.51" length="9.03" shape="351.60,1742.80 351.95,1745.25 353.00,1747.00 354.75,1748.05 357.20,1748.40"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="13.89" length="14.40" shape="351.60,1742.80 351.60,1757.20"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="8.00" length="4.07" shape="351.60,1742.80 351.05,1746.65 350.96,1746.80"/>
    </edge>
    <edge id=":B5_14" function="internal">
        <lane id=":B5_14_0" index="0" speed="8.00" length="10.13" shape="350.96,1746.80 349.40,1749.40 346.65,1751.05 342.80,1751.60"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="6.51" length="9.03" shape="342.80,1748.40 345.25,1748.05 347.00,1747.00 348.05,1745.25 348.40,1742.80"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="13.89" length="14.40" shape="342.80,1748.40 357.20,1748.40"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="8.00" length="4.07" shape="342.80,1748.40 346.65,1748.95 346.80,1749.04"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="8.00" length="10.13" shape="346.80,1749.04 349.40,1750.60 351.05,1753.35 351.60,1757.20"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="6.51" length="9.03" shape="348.40,2107.20 348.05,2104.75 347.00,2103.00 345.25,2101.95 342.80,2101.60"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="13.89" length="14.40" shape="348.40,2107.20 348.40,2092.80"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" speed="8.00" length="4.07" shape="348.40,2107.20 348.95,2103.35 349.04,2103.20"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" speed="8.00" length="10.13" shape="349.04,2103.20 350.60,2100.60 353.35,2098.95 357.20,2098.40"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="6.51" length="9.03" shape="357.20,2101.60 354.75,2101.95 353.00,2103.00 351.95,2104.75 351.60,2107.20"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="13.89" length="14.40" shape="357.20,2101.60 342.80,2101.60"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="8.00" length="4.07" shape="357.20,2101.60 353.35,2101.05 353.20,2100.96"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" speed="8.00" length="10.13" shape="353.20,2100.96 350.60,2099.40 348.95,2096.65 348.40,2092.80"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" speed="6.51" length="9.03" shape="351.60,2092.80 351.95,2095.25 353.00,2097.00 354.75,2098.05 357.20,2098.40"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" speed="13.89" length="14.40" shape="351.60,2092.80 351.60,2107.20"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="8.00" length="4.07" shape="351.60,2092.80 351.05,2096.65 350.96,2096.80"/>
    </edge>
    <edge id=":B6_14" function="internal">
        <lane id=":B6_14_0" index="0" speed="8.00" length="10.13" shape="350.96,2096.80 349.40,2099.40 346.65,2101.05 342.80,2101.60"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="6.51" length="9.03" shape="342.80,2098.40 345.25,2098.05 347.00,2097.00 348.05,2095.25 348.40,2092.80"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" speed="13.89" length="14.40" shape="342.80,2098.40 357.20,2098.40"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="8.00" length="4.07" shape="342.80,2098.40 346.65,2098.95 346.80,2099.04"/>
    </edge>
    <edge id=":B6_15" function="internal">
        <lane id=":B6_15_0" index="0" speed="8.00" length="10.13" shape="346.80,2099.04 349.40,2100.60 351.05,2103.35 351.60,2107.20"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="6.51" length="9.03" shape="348.40,2457.20 348.05,2454.75 347.00,2453.00 345.25,2451.95 342.80,2451.60"/>
    </edge>
    <edge id=":B7_1" function="internal">
        <lane id=":B7_1_0" index="0" speed="13.89" length="14.40" shape="348.40,2457.20 348.40,2442.80"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" speed="8.00" length="4.07" shape="348.40,2457.20 348.95,2453.35 349.04,2453.20"/>
    </edge>
    <edge id=":B7_12" function="internal">
        <lane id=":B7_12_0" index="0" speed="8.00" length="10.13" shape="349.04,2453.20 350.60,2450.60 353.35,2448.95 357.20,2448.40"/>
    </edge>
    <edge id=":B7_3" function="internal">
        <lane id=":B7_3_0" index="0" speed="6.51" length="9.03" shape="357.20,2451.60 354.75,2451.95 353.00,2453.00 351.95,2454.75 351.60,2457.20"/>
    </edge>
    <edge id=":B7_4" function="internal">
        <lane id=":B7_4_0" index="0" speed="13.89" length="14.40" shape="357.20,2451.60 342.80,2451.60"/>
    </edge>
    <edge id=":B7_5" function="internal">
        <lane id=":B7_5_0" index="0" speed="8.00" length="4.07" shape="357.20,2451.60 353.35,2451.05 353.20,2450.96"/>
    </edge>
    <edge id=":B7_13" function="internal">
        <lane id=":B7_13_0" index="0" speed="8.00" length="10.13" shape="353.20,2450.96 350.60,2449.40 348.95,2446.65 348.40,2442.80"/>
    </edge>
    <edge id=":B7_6" function="internal">
        <lane id=":B7_6_0" index="0" speed="6.51" length="9.03" shape="351.60,2442.80 351.95,2445.25 353.00,2447.00 354.75,2448.05 357.20,2448.40"/>
    </edge>
    <edge id=":B7_7" function="internal">
        <lane id=":B7_7_0" index="0" speed="13.89" length="14.40" shape="351.60,2442.80 351.60,2457.20"/>
    </edge>
    <edge id=":B7_8" function="internal">
        <lane id=":B7_8_0" index="0" speed="8.00" length="4.07" shape="351.60,2442.80 351.05,2446.65 350.96,2446.80"/>
    </edge>
    <edge id=":B7_14" function="internal">
        <lane id=":B7_14_0" index="0" speed="8.00" length="10.13" shape="350.96,2446.80 349.40,2449.40 346.65,2451.05 342.80,2451.60"/>
    </edge>
    <edge id=":B7_9" function="internal">
        <lane id=":B7_9_0" index="0" speed="6.51" length="9.03" shape="342.80,2448.40 345.25,2448.05 347.00,2447.00 348.05,2445.25 348.40,2442.80"/>
    </edge>
    <edge id=":B7_10" function="internal">
        <lane id=":B7_10_0" index="0" speed="13.89" length="14.40" shape="342.80,2448.40 357.20,2448.40"/>
    </edge>
    <edge id=":B7_11" function="internal">
        <lane id=":B7_11_0" index="0" speed="8.00" length="4.07" shape="342.80,2448.40 346.65,2448.95 346.80,2449.04"/>
    </edge>
    <edge id=":B7_15" function="internal">
        <lane id=":B7_15_0" index="0" speed="8.00" length="10.13" shape="346.80,2449.04 349.40,2450.60 351.05,2453.35 351.60,2457.20"/>
    </edge>
    <edge id=":B8_0" function="internal">
        <lane id=":B8_0_0" index="0" speed="6.51" length="9.03" shape="348.40,2807.20 348.05,2804.75 347.00,2803.00 345.25,2801.95 342.80,2801.60"/>
    </edge>
    <edge id=":B8_1" function="internal">
        <lane id=":B8_1_0" index="0" speed="13.89" length="14.40" shape="348.40,2807.20 348.40,2792.80"/>
    </edge>
    <edge id=":B8_2" function="internal">
        <lane id=":B8_2_0" index="0" speed="8.00" length="4.07" shape="348.40,2807.20 348.95,2803.35 349.04,2803.20"/>
    </edge>
    <edge id=":B8_12" function="internal">
        <lane id=":B8_12_0" index="0" speed="8.00" length="10.13" shape="349.04,2803.20 350.60,2800.60 353.35,2798.95 357.20,2798.40"/>
    </edge>
    <edge id=":B8_3" function="internal">
        <lane id=":B8_3_0" index="0" speed="6.51" length="9.03" shape="357.20,2801.60 354.75,2801.95 353.00,2803.00 351.95,2804.75 351.60,2807.20"/>
    </edge>
    <edge id=":B8_4" function="internal">
        <lane id=":B8_4_0" index="0" speed="13.89" length="14.40" shape="357.20,2801.60 342.80,2801.60"/>
    </edge>
    <edge id=":B8_5" function="internal">
        <lane id=":B8_5_0" index="0" speed="8.00" length="4.07" shape="357.20,2801.60 353.35,2801.05 353.20,2800.96"/>
    </edge>
    <edge id=":B8_13" function="internal">
        <lane id=":B8_13_0" index="0" speed="8.00" length="10.13" shape="353.20,2800.96 350.60,2799.40 348.95,2796.65 348.40,2792.80"/>
    </edge>
    <edge id=":B8_6" function="internal">
        <lane id=":B8_6_0" index="0" speed="6.51" length="9.03" shape="351.60,2792.80 351.95,2795.25 353.00,2797.00 354.75,2798.05 357.20,2798.40"/>
    </edge>
    <edge id=":B8_7" function="internal">
        <lane id=":B8_7_0" index="0" speed="13.89" length="14.40" shape="351.60,2792.80 351.60,2807.20"/>
    </edge>
    <edge id=":B8_8" function="internal">
        <lane id=":B8_8_0" index="0" speed="8.00" length="4.07" shape="351.60,2792.80 351.05,2796.65 350.96,2796.80"/>
    </edge>
    <edge id=":B8_14" function="internal">
        <lane id=":B8_14_0" index="0" speed="8.00" length="10.13" shape="350.96,2796.80 349.40,2799.40 346.65,2801.05 342.80,2801.60"/>
    </edge>
    <edge id=":B8_9" function="internal">
        <lane id=":B8_9_0" index="0" speed="6.51" length="9.03" shape="342.80,2798.40 345.25,2798.05 347.00,2797.00 348.05,2795.25 348.40,2792.80"/>
    </edge>
    <edge id=":B8_10" function="internal">
        <lane id=":B8_10_0" index="0" speed="13.89" length="14.40" shape="342.80,2798.40 357.20,2798.40"/>
    </edge>
    <edge id=":B8_11" function="internal">
        <lane id=":B8_11_0" index="0" speed="8.00" length="4.07" shape="342.80,2798.40 346.65,2798.95 346.80,2799.04"/>
    </edge>
    <edge id=":B8_15" function="internal">
        <lane id=":B8_15_0" index="0" speed="8.00" length="10.13" shape="346.80,2799.04 349.40,2800.60 351.05,2803.35 351.60,2807.20"/>
    </edge>
    <edge id=":B9_0" function="internal">
        <lane id=":B9_0_0" index="0" speed="13.89" length="14.40" shape="357.20,3151.60 342.80,3151.60"/>
    </edge>
    <edge id=":B9_1" function="internal">
        <lane id=":B9_1_0" index="0" speed="8.00" length="4.07" shape="357.20,3151.60 353.35,3151.05 353.20,3150.96"/>
    </edge>
    <edge id=":B9_6" function="internal">
        <lane id=":B9_6_0" index="0" speed="8.00" length="10.13" shape="353.20,3150.96 350.60,3149.40 348.95,3146.65 348.40,3142.80"/>
    </edge>
    <edge id=":B9_2" function="internal">
        <lane id=":B9_2_0" index="0" speed="6.51" length="9.03" shape="351.60,3142.80 351.95,3145.25 353.00,3147.00 354.75,3148.05 357.20,3148.40"/>
    </edge>
    <edge id=":B9_3" function="internal">
        <lane id=":B9_3_0" index="0" speed="8.00" length="14.19" shape="351.60,3142.80 351.05,3146.65 349.40,3149.40 346.65,3151.05 342.80,3151.60"/>
    </edge>
    <edge id=":B9_4" function="internal">
        <lane id=":B9_4_0" index="0" speed="6.51" length="9.03" shape="342.80,3148.40 345.25,3148.05 347.00,3147.00 348.05,3145.25 348.40,3142.80"/>
    </edge>
    <edge id=":B9_5" function="internal">
        <lane id=":B9_5_0" index="0" speed="13.89" length="14.40" shape="342.80,3148.40 357.20,3148.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="698.40,7.20 698.05,4.75 697.00,3.00 695.25,1.95 692.80,1.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="8.00" length="14.19" shape="698.40,7.20 698.95,3.35 700.60,0.60 703.35,-1.05 707.20,-1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="6.51" length="9.03" shape="707.20,1.60 704.75,1.95 703.00,3.00 701.95,4.75 701.60,7.20"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="13.89" length="14.40" shape="707.20,1.60 692.80,1.60"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="14.40" shape="692.80,-1.60 707.20,-1.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="8.00" length="4.07" shape="692.80,-1.60 696.65,-1.05 696.80,-0.96"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="8.00" length="10.13" shape="696.80,-0.96 699.40,0.60 701.05,3.35 701.60,7.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="698.40,357.20 698.05,354.75 697.00,353.00 695.25,351.95 692.80,351.60"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="14.40" shape="698.40,357.20 698.40,342.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="8.00" length="4.07" shape="698.40,357.20 698.95,353.35 699.04,353.20"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="8.00" length="10.13" shape="699.04,353.20 700.60,350.60 703.35,348.95 707.20,348.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="6.51" length="9.03" shape="707.20,351.60 704.75,351.95 703.00,353.00 701.95,354.75 701.60,357.20"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="13.89" length="14.40" shape="707.20,351.60 692.80,351.60"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="8.00" length="4.07" shape="707.20,351.60 703.35,351.05 703.20,350.96"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="8.00" length="10.13" shape="703.20,350.96 700.60,349.40 698.95,346.65 698.40,342.80"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.51" length="9.03" shape="701.60,342.80 701.95,345.25 703.00,347.00 704.75,348.05 707.20,348.40"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="13.89" length="14.40" shape="701.60,342.80 701.60,357.20"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="8.00" length="4.07" shape="701.60,342.80 701.05,346.65 700.96,346.80"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="8.00" length="10.13" shape="700.96,346.80 699.40,349.40 696.65,351.05 692.80,351.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.51" length="9.03" shape="692.80,348.40 695.25,348.05 697.00,347.00 698.05,345.25 698.40,342.80"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="13.89" length="14.40" shape="692.80,348.40 707.20,348.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="8.00" length="4.07" shape="692.80,348.40 696.65,348.95 696.80,349.04"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="8.00" length="10.13" shape="696.80,349.04 699.40,350.60 701.05,353.35 701.60,357.20"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="698.40,707.20 698.05,704.75 697.00,703.00 695.25,701.95 692.80,701.60"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="14.40" shape="698.40,707.20 698.40,692.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="8.00" length="4.07" shape="698.40,707.20 698.95,703.35 699.04,703.20"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="8.00" length="10.13" shape="699.04,703.20 700.60,700.60 703.35,698.95 707.20,698.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="6.51" length="9.03" shape="707.20,701.60 704.75,701.95 703.00,703.00 701.95,704.75 701.60,707.20"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.89" length="14.40" shape="707.20,701.60 692.80,701.60"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="8.00" length="4.07" shape="707.20,701.60 703.35,701.05 703.20,700.96"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="8.00" length="10.13" shape="703.20,700.96 700.60,699.40 698.95,696.65 698.40,692.80"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="6.51" length="9.03" shape="701.60,692.80 701.95,695.25 703.00,697.00 704.75,698.05 707.20,698.40"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="13.89" length="14.40" shape="701.60,692.80 701.60,707.20"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="8.00" length="4.07" shape="701.60,692.80 701.05,696.65 700.96,696.80"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="8.00" length="10.13" shape="700.96,696.80 699.40,699.40 696.65,701.05 692.80,701.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="6.51" length="9.03" shape="692.80,698.40 695.25,698.05 697.00,697.00 698.05,695.25 698.40,692.80"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="13.89" length="14.40" shape="692.80,698.40 707.20,698.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="8.00" length="4.07" shape="692.80,698.40 696.65,698.95 696.80,699.04"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="8.00" length="10.13" shape="696.80,699.04 699.40,700.60 701.05,703.35 701.60,707.20"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="698.40,1057.20 698.05,1054.75 697.00,1053.00 695.25,1051.95 692.80,1051.60"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="14.40" shape="698.40,1057.20 698.40,1042.80"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.00" length="4.07" shape="698.40,1057.20 698.95,1053.35 699.04,1053.20"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="8.00" length="10.13" shape="699.04,1053.20 700.60,1050.60 703.35,1048.95 707.20,1048.40"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="6.51" length="9.03" shape="707.20,1051.60 704.75,1051.95 703.00,1053.00 701.95,1054.75 701.60,1057.20"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.89" length="14.40" shape="707.20,1051.60 692.80,1051.60"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="8.00" length="4.07" shape="707.20,1051.60 703.35,1051.05 703.20,1050.96"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="8.00" length="10.13" shape="703.20,1050.96 700.60,1049.40 698.95,1046.65 698.40,1042.80"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="6.51" length="9.03" shape="701.60,1042.80 701.95,1045.25 703.00,1047.00 704.75,1048.05 707.20,1048.40"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="13.89" length="14.40" shape="701.60,1042.80 701.60,1057.20"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="8.00" length="4.07" shape="701.60,1042.80 701.05,1046.65 700.96,1046.80"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="8.00" length="10.13" shape="700.96,1046.80 699.40,1049.40 696.65,1051.05 692.80,1051.60"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="6.51" length="9.03" shape="692.80,1048.40 695.25,1048.05 697.00,1047.00 698.05,1045.25 698.40,1042.80"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="13.89" length="14.40" shape="692.80,1048.40 707.20,1048.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="8.00" length="4.07" shape="692.80,1048.40 696.65,1048.95 696.80,1049.04"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="8.00" length="10.13" shape="696.80,1049.04 699.40,1050.60 701.05,1053.35 701.60,1057.20"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" shape="698.40,1407.20 698.05,1404.75 697.00,1403.00 695.25,1401.95 692.80,1401.60"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="14.40" shape="698.40,1407.20 698.40,1392.80"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.00" length="4.07" shape="698.40,1407.20 698.95,1403.35 699.04,1403.20"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="8.00" length="10.13" shape="699.04,1403.20 700.60,1400.60 703.35,1398.95 707.20,1398.40"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="6.51" length="9.03" shape="707.20,1401.60 704.75,1401.95 703.00,1403.00 701.95,1404.75 701.60,1407.20"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="14.40" shape="707.20,1401.60 692.80,1401.60"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="8.00" length="4.07" shape="707.20,1401.60 703.35,1401.05 703.20,1400.96"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="8.00" length="10.13" shape="703.20,1400.96 700.60,1399.40 698.95,1396.65 698.40,1392.80"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="6.51" length="9.03" shape="701.60,1392.80 701.95,1395.25 703.00,1397.00 704.75,1398.05 707.20,1398.40"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="13.89" length="14.40" shape="701.60,1392.80 701.60,1407.20"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="8.00" length="4.07" shape="701.60,1392.80 701.05,1396.65 700.96,1396.80"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="8.00" length="10.13" shape="700.96,1396.80 699.40,1399.40 696.65,1401.05 692.80,1401.60"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="6.51" length="9.03" shape="692.80,1398.40 695.25,1398.05 697.00,1397.00 698.05,1395.25 698.40,1392.80"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="13.89" length="14.40" shape="692.80,1398.40 707.20,1398.40"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="8.00" length="4.07" shape="692.80,1398.40 696.65,1398.95 696.80,1399.04"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="8.00" length="10.13" shape="696.80,1399.04 699.40,1400.60 701.05,1403.35 701.60,1407.20"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="6.51" length="9.03" shape="698.40,1757.20 698.05,1754.75 697.00,1753.00 695.25,1751.95 692.80,1751.60"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.89" length="14.40" shape="698.40,1757.20 698.40,1742.80"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="8.00" length="4.07" shape="698.40,1757.20 698.95,1753.35 699.04,1753.20"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="8.00" length="10.13" shape="699.04,1753.20 700.60,1750.60 703.35,1748.95 707.20,1748.40"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="6.51" length="9.03" shape="707.20,1751.60 704.75,1751.95 703.00,1753.00 701.95,1754.75 701.60,1757.20"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="13.89" length="14.40" shape="707.20,1751.60 692.80,1751.60"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="8.00" length="4.07" shape="707.20,1751.60 703.35,1751.05 703.20,1750.96"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="8.00" length="10.13" shape="703.20,1750.96 700.60,1749.40 698.95,1746.65 698.40,1742.80"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="6.51" length="9.03" shape="701.60,1742.80 701.95,1745.25 703.00,1747.00 704.75,1748.05 707.20,1748.40"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="13.89" length="14.40" shape="701.60,1742.80 701.60,1757.20"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="8.00" length="4.07" shape="701.60,1742.80 701.05,1746.65 700.96,1746.80"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" speed="8.00" length="10.13" shape="700.96,1746.80 699.40,1749.40 696.65,1751.05 692.80,1751.60"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="6.51" length="9.03" shape="692.80,1748.40 695.25,1748.05 697.00,1747.00 698.05,1745.25 698.40,1742.80"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="13.89" length="14.40" shape="692.80,1748.40 707.20,1748.40"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="8.00" length="4.07" shape="692.80,1748.40 696.65,1748.95 696.80,1749.04"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="8.00" length="10.13" shape="696.80,1749.04 699.40,1750.60 701.05,1753.35 701.60,1757.20"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="6.51" length="9.03" shape="698.40,2107.20 698.05,2104.75 697.00,2103.00 695.25,2101.95 692.80,2101.60"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="13.89" length="14.40" shape="698.40,2107.20 698.40,2092.80"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" speed="8.00" length="4.07" shape="698.40,2107.20 698.95,2103.35 699.04,2103.20"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="8.00" length="10.13" shape="699.04,2103.20 700.60,2100.60 703.35,2098.95 707.20,2098.40"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="6.51" length="9.03" shape="707.20,2101.60 704.75,2101.95 703.00,2103.00 701.95,2104.75 701.60,2107.20"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="13.89" length="14.40" shape="707.20,2101.60 692.80,2101.60"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="8.00" length="4.07" shape="707.20,2101.60 703.35,2101.05 703.20,2100.96"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="8.00" length="10.13" shape="703.20,2100.96 700.60,2099.40 698.95,2096.65 698.40,2092.80"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" speed="6.51" length="9.03" shape="701.60,2092.80 701.95,2095.25 703.00,2097.00 704.75,2098.05 707.20,2098.40"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="13.89" length="14.40" shape="701.60,2092.80 701.60,2107.20"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="8.00" length="4.07" shape="701.60,2092.80 701.05,2096.65 700.96,2096.80"/>
    </edge>
    <edge id=":C6_14" function="internal">
        <lane id=":C6_14_0" index="0" speed="8.00" length="10.13" shape="700.96,2096.80 699.40,2099.40 696.65,2101.05 692.80,2101.60"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="6.51" length="9.03" shape="692.80,2098.40 695.25,2098.05 697.00,2097.00 698.05,2095.25 698.40,2092.80"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" speed="13.89" length="14.40" shape="692.80,2098.40 707.20,2098.40"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="8.00" length="4.07" shape="692.80,2098.40 696.65,2098.95 696.80,2099.04"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" speed="8.00" length="10.13" shape="696.80,2099.04 699.40,2100.60 701.05,2103.35 701.60,2107.20"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="6.51" length="9.03" shape="698.40,2457.20 698.05,2454.75 697.00,2453.00 695.25,2451.95 692.80,2451.60"/>
    </edge>
    <edge id=":C7_1" function="internal">
        <lane id=":C7_1_0" index="0" speed="13.89" length="14.40" shape="698.40,2457.20 698.40,2442.80"/>
    </edge>
    <edge id=":C7_2" function="internal">
        <lane id=":C7_2_0" index="0" speed="8.00" length="4.07" shape="698.40,2457.20 698.95,2453.35 699.04,2453.20"/>
    </edge>
    <edge id=":C7_12" function="internal">
        <lane id=":C7_12_0" index="0" speed="8.00" length="10.13" shape="699.04,2453.20 700.60,2450.60 703.35,2448.95 707.20,2448.40"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" speed="6.51" length="9.03" shape="707.20,2451.60 704.75,2451.95 703.00,2453.00 701.95,2454.75 701.60,2457.20"/>
    </edge>
    <edge id=":C7_4" function="internal">
        <lane id=":C7_4_0" index="0" speed="13.89" length="14.40" shape="707.20,2451.60 692.80,2451.60"/>
    </edge>
    <edge id=":C7_5" function="internal">
        <lane id=":C7_5_0" index="0" speed="8.00" length="4.07" shape="707.20,2451.60 703.35,2451.05 703.20,2450.96"/>
    </edge>
    <edge id=":C7_13" function="internal">
        <lane id=":C7_13_0" index="0" speed="8.00" length="10.13" shape="703.20,2450.96 700.60,2449.40 698.95,2446.65 698.40,2442.80"/>
    </edge>
    <edge id=":C7_6" function="internal">
        <lane id=":C7_6_0" index="0" speed="6.51" length="9.03" shape="701.60,2442.80 701.95,2445.25 703.00,2447.00 704.75,2448.05 707.20,2448.40"/>
    </edge>
    <edge id=":C7_7" function="internal">
        <lane id=":C7_7_0" index="0" speed="13.89" length="14.40" shape="701.60,2442.80 701.60,2457.20"/>
    </edge>
    <edge id=":C7_8" function="internal">
        <lane id=":C7_8_0" index="0" speed="8.00" length="4.07" shape="701.60,2442.80 701.05,2446.65 700.96,2446.80"/>
    </edge>
    <edge id=":C7_14" function="internal">
        <lane id=":C7_14_0" index="0" speed="8.00" length="10.13" shape="700.96,2446.80 699.40,2449.40 696.65,2451.05 692.80,2451.60"/>
    </edge>
    <edge id=":C7_9" function="internal">
        <lane id=":C7_9_0" index="0" speed="6.51" length="9.03" shape="692.80,2448.40 695.25,2448.05 697.00,2447.00 698.05,2445.25 698.40,2442.80"/>
    </edge>
    <edge id=":C7_10" function="internal">
        <lane id=":C7_10_0" index="0" speed="13.89" length="14.40" shape="692.80,2448.40 707.20,2448.40"/>
    </edge>
    <edge id=":C7_11" function="internal">
        <lane id=":C7_11_0" index="0" speed="8.00" length="4.07" shape="692.80,2448.40 696.65,2448.95 696.80,2449.04"/>
    </edge>
    <edge id=":C7_15" function="internal">
        <lane id=":C7_15_0" index="0" speed="8.00" length="10.13" shape="696.80,2449.04 699.40,2450.60 701.05,2453.35 701.60,2457.20"/>
    </edge>
    <edge id=":C8_0" function="internal">
        <lane id=":C8_0_0" index="0" speed="6.51" length="9.03" shape="698.40,2807.20 698.05,2804.75 697.00,2803.00 695.25,2801.95 692.80,2801.60"/>
    </edge>
    <edge id=":C8_1" function="internal">
        <lane id=":C8_1_0" index="0" speed="13.89" length="14.40" shape="698.40,2807.20 698.40,2792.80"/>
    </edge>
    <edge id=":C8_2" function="internal">
        <lane id=":C8_2_0" index="0" speed="8.00" length="4.07" shape="698.40,2807.20 698.95,2803.35 699.04,2803.20"/>
    </edge>
    <edge id=":C8_12" function="internal">
        <lane id=":C8_12_0" index="0" speed="8.00" length="10.13" shape="699.04,2803.20 700.60,2800.60 703.35,2798.95 707.20,2798.40"/>
    </edge>
    <edge id=":C8_3" function="internal">
        <lane id=":C8_3_0" index="0" speed="6.51" length="9.03" shape="707.20,2801.60 704.75,2801.95 703.00,2803.00 701.95,2804.75 701.60,2807.20"/>
    </edge>
    <edge id=":C8_4" function="internal">
        <lane id=":C8_4_0" index="0" speed="13.89" length="14.40" shape="707.20,2801.60 692.80,2801.60"/>
    </edge>
    <edge id=":C8_5" function="internal">
        <lane id=":C8_5_0" index="0" speed="8.00" length="4.07" shape="707.20,2801.60 703.35,2801.05 703.20,2800.96"/>
    </edge>
    <edge id=":C8_13" function="internal">
        <lane id=":C8_13_0" index="0" speed="8.00" length="10.13" shape="703.20,2800.96 700.60,2799.40 698.95,2796.65 698.40,2792.80"/>
    </edge>
    <edge id=":C8_6" function="internal">
        <lane id=":C8_6_0" index="0" speed="6.51" length="9.03" shape="701.60,2792.80 701.95,2795.25 703.00,2797.00 704.75,2798.05 707.20,2798.40"/>
    </edge>
    <edge id=":C8_7" function="internal">
        <lane id=":C8_7_0" index="0" speed="13.89" length="14.40" shape="701.60,2792.80 701.60,2807.20"/>
    </edge>
    <edge id=":C8_8" function="internal">
        <lane id=":C8_8_0" index="0" speed="8.00" length="4.07" shape="701.60,2792.80 701.05,2796.65 700.96,2796.80"/>
    </edge>
    <edge id=":C8_14" function="internal">
        <lane id=":C8_14_0" index="0" speed="8.00" length="10.13" shape="700.96,2796.80 699.40,2799.40 696.65,2801.05 692.80,2801.60"/>
    </edge>
    <edge id=":C8_9" function="internal">
        <lane id=":C8_9_0" index="0" speed="6.51" length="9.03" shape="692.80,2798.40 695.25,2798.05 697.00,2797.00 698.05,2795.25 698.40,2792.80"/>
    </edge>
    <edge id=":C8_10" function="internal">
        <lane id=":C8_10_0" index="0" speed="13.89" length="14.40" shape="692.80,2798.40 707.20,2798.40"/>
    </edge>
    <edge id=":C8_11" function="internal">
        <lane id=":C8_11_0" index="0" speed="8.00" length="4.07" shape="692.80,2798.40 696.65,2798.95 696.80,2799.04"/>
    </edge>
    <edge id=":C8_15" function="internal">
        <lane id=":C8_15_0" index="0" speed="8.00" length="10.13" shape="696.80,2799.04 699.40,2800.60 701.05,2803.35 701.60,2807.20"/>
    </edge>
    <edge id=":C9_0" function="internal">
        <lane id=":C9_0_0" index="0" speed="13.89" length="14.40" shape="707.20,3151.60 692.80,3151.60"/>
    </edge>
    <edge id=":C9_1" function="internal">
        <lane id=":C9_1_0" index="0" speed="8.00" length="4.07" shape="707.20,3151.60 703.35,3151.05 703.20,3150.96"/>
    </edge>
    <edge id=":C9_6" function="internal">
        <lane id=":C9_6_0" index="0" speed="8.00" length="10.13" shape="703.20,3150.96 700.60,3149.40 698.95,3146.65 698.40,3142.80"/>
    </edge>
    <edge id=":C9_2" function="internal">
        <lane id=":C9_2_0" index="0" speed="6.51" length="9.03" shape="701.60,3142.80 701.95,3145.25 703.00,3147.00 704.75,3148.05 707.20,3148.40"/>
    </edge>
    <edge id=":C9_3" function="internal">
        <lane id=":C9_3_0" index="0" speed="8.00" length="14.19" shape="701.60,3142.80 701.05,3146.65 699.40,3149.40 696.65,3151.05 692.80,3151.60"/>
    </edge>
    <edge id=":C9_4" function="internal">
        <lane id=":C9_4_0" index="0" speed="6.51" length="9.03" shape="692.80,3148.40 695.25,3148.05 697.00,3147.00 698.05,3145.25 698.40,3142.80"/>
    </edge>
    <edge id=":C9_5" function="internal">
        <lane id=":C9_5_0" index="0" speed="13.89" length="14.40" shape="692.80,3148.40 707.20,3148.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="1048.40,7.20 1048.05,4.75 1047.00,3.00 1045.25,1.95 1042.80,1.60"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="8.00" length="14.19" shape="1048.40,7.20 1048.95,3.35 1050.60,0.60 1053.35,-1.05 1057.20,-1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="6.51" length="9.03" shape="1057.20,1.60 1054.75,1.95 1053.00,3.00 1051.95,4.75 1051.60,7.20"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="13.89" length="14.40" shape="1057.20,1.60 1042.80,1.60"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="14.40" shape="1042.80,-1.60 1057.20,-1.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="8.00" length="4.07" shape="1042.80,-1.60 1046.65,-1.05 1046.80,-0.96"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="8.00" length="10.13" shape="1046.80,-0.96 1049.40,0.60 1051.05,3.35 1051.60,7.20"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="1048.40,357.20 1048.05,354.75 1047.00,353.00 1045.25,351.95 1042.80,351.60"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="14.40" shape="1048.40,357.20 1048.40,342.80"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.00" length="4.07" shape="1048.40,357.20 1048.95,353.35 1049.04,353.20"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="8.00" length="10.13" shape="1049.04,353.20 1050.60,350.60 1053.35,348.95 1057.20,348.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="6.51" length="9.03" shape="1057.20,351.60 1054.75,351.95 1053.00,353.00 1051.95,354.75 1051.60,357.20"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="14.40" shape="1057.20,351.60 1042.80,351.60"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.00" length="4.07" shape="1057.20,351.60 1053.35,351.05 1053.20,350.96"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="8.00" length="10.13" shape="1053.20,350.96 1050.60,349.40 1048.95,346.65 1048.40,342.80"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="6.51" length="9.03" shape="1051.60,342.80 1051.95,345.25 1053.00,347.00 1054.75,348.05 1057.20,348.40"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="13.89" length="14.40" shape="1051.60,342.80 1051.60,357.20"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="8.00" length="4.07" shape="1051.60,342.80 1051.05,346.65 1050.96,346.80"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="8.00" length="10.13" shape="1050.96,346.80 1049.40,349.40 1046.65,351.05 1042.80,351.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="6.51" length="9.03" shape="1042.80,348.40 1045.25,348.05 1047.00,347.00 1048.05,345.25 1048.40,342.80"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="13.89" length="14.40" shape="1042.80,348.40 1057.20,348.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="8.00" length="4.07" shape="1042.80,348.40 1046.65,348.95 1046.80,349.04"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="8.00" length="10.13" shape="1046.80,349.04 1049.40,350.60 1051.05,353.35 1051.60,357.20"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="1048.40,707.20 1048.05,704.75 1047.00,703.00 1045.25,701.95 1042.80,701.60"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="14.40" shape="1048.40,707.20 1048.40,692.80"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.00" length="4.07" shape="1048.40,707.20 1048.95,703.35 1049.04,703.20"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="8.00" length="10.13" shape="1049.04,703.20 1050.60,700.60 1053.35,698.95 1057.20,698.40"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="6.51" length="9.03" shape="1057.20,701.60 1054.75,701.95 1053.00,703.00 1051.95,704.75 1051.60,707.20"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="14.40" shape="1057.20,701.60 1042.80,701.60"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="8.00" length="4.07" shape="1057.20,701.60 1053.35,701.05 1053.20,700.96"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="8.00" length="10.13" shape="1053.20,700.96 1050.60,699.40 1048.95,696.65 1048.40,692.80"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="6.51" length="9.03" shape="1051.60,692.80 1051.95,695.25 1053.00,697.00 1054.75,698.05 1057.20,698.40"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="13.89" length="14.40" shape="1051.60,692.80 1051.60,707.20"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="8.00" length="4.07" shape="1051.60,692.80 1051.05,696.65 1050.96,696.80"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="8.00" length="10.13" shape="1050.96,696.80 1049.40,699.40 1046.65,701.05 1042.80,701.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="6.51" length="9.03" shape="1042.80,698.40 1045.25,698.05 1047.00,697.00 1048.05,695.25 1048.40,692.80"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="13.89" length="14.40" shape="1042.80,698.40 1057.20,698.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="8.00" length="4.07" shape="1042.80,698.40 1046.65,698.95 1046.80,699.04"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="8.00" length="10.13" shape="1046.80,699.04 1049.40,700.60 1051.05,703.35 1051.60,707.20"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="1048.40,1057.20 1048.05,1054.75 1047.00,1053.00 1045.25,1051.95 1042.80,1051.60"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="14.40" shape="1048.40,1057.20 1048.40,1042.80"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.00" length="4.07" shape="1048.40,1057.20 1048.95,1053.35 1049.04,1053.20"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="8.00" length="10.13" shape="1049.04,1053.20 1050.60,1050.60 1053.35,1048.95 1057.20,1048.40"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="6.51" length="9.03" shape="1057.20,1051.60 1054.75,1051.95 1053.00,1053.00 1051.95,1054.75 1051.60,1057.20"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="13.89" length="14.40" shape="1057.20,1051.60 1042.80,1051.60"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="8.00" length="4.07" shape="1057.20,1051.60 1053.35,1051.05 1053.20,1050.96"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="8.00" length="10.13" shape="1053.20,1050.96 1050.60,1049.40 1048.95,1046.65 1048.40,1042.80"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="6.51" length="9.03" shape="1051.60,1042.80 1051.95,1045.25 1053.00,1047.00 1054.75,1048.05 1057.20,1048.40"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="13.89" length="14.40" shape="1051.60,1042.80 1051.60,1057.20"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="8.00" length="4.07" shape="1051.60,1042.80 1051.05,1046.65 1050.96,1046.80"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="8.00" length="10.13" shape="1050.96,1046.80 1049.40,1049.40 1046.65,1051.05 1042.80,1051.60"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="6.51" length="9.03" shape="1042.80,1048.40 1045.25,1048.05 1047.00,1047.00 1048.05,1045.25 1048.40,1042.80"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="13.89" length="14.40" shape="1042.80,1048.40 1057.20,1048.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="8.00" length="4.07" shape="1042.80,1048.40 1046.65,1048.95 1046.80,1049.04"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="8.00" length="10.13" shape="1046.80,1049.04 1049.40,1050.60 1051.05,1053.35 1051.60,1057.20"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" shape="1048.40,1407.20 1048.05,1404.75 1047.00,1403.00 1045.25,1401.95 1042.80,1401.60"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="14.40" shape="1048.40,1407.20 1048.40,1392.80"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.00" length="4.07" shape="1048.40,1407.20 1048.95,1403.35 1049.04,1403.20"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="8.00" length="10.13" shape="1049.04,1403.20 1050.60,1400.60 1053.35,1398.95 1057.20,1398.40"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="6.51" length="9.03" shape="1057.20,1401.60 1054.75,1401.95 1053.00,1403.00 1051.95,1404.75 1051.60,1407.20"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="13.89" length="14.40" shape="1057.20,1401.60 1042.80,1401.60"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="8.00" length="4.07" shape="1057.20,1401.60 1053.35,1401.05 1053.20,1400.96"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="8.00" length="10.13" shape="1053.20,1400.96 1050.60,1399.40 1048.95,1396.65 1048.40,1392.80"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="6.51" length="9.03" shape="1051.60,1392.80 1051.95,1395.25 1053.00,1397.00 1054.75,1398.05 1057.20,1398.40"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="13.89" length="14.40" shape="1051.60,1392.80 1051.60,1407.20"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="8.00" length="4.07" shape="1051.60,1392.80 1051.05,1396.65 1050.96,1396.80"/>
    </edge>
    <edge id=":D4_14" function="internal">
        <lane id=":D4_14_0" index="0" speed="8.00" length="10.13" shape="1050.96,1396.80 1049.40,1399.40 1046.65,1401.05 1042.80,1401.60"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="6.51" length="9.03" shape="1042.80,1398.40 1045.25,1398.05 1047.00,1397.00 1048.05,1395.25 1048.40,1392.80"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="13.89" length="14.40" shape="1042.80,1398.40 1057.20,1398.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="8.00" length="4.07" shape="1042.80,1398.40 1046.65,1398.95 1046.80,1399.04"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="8.00" length="10.13" shape="1046.80,1399.04 1049.40,1400.60 1051.05,1403.35 1051.60,1407.20"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="6.51" length="9.03" shape="1048.40,1757.20 1048.05,1754.75 1047.00,1753.00 1045.25,1751.95 1042.80,1751.60"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.89" length="14.40" shape="1048.40,1757.20 1048.40,1742.80"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="8.00" length="4.07" shape="1048.40,1757.20 1048.95,1753.35 1049.04,1753.20"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" speed="8.00" length="10.13" shape="1049.04,1753.20 1050.60,1750.60 1053.35,1748.95 1057.20,1748.40"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="6.51" length="9.03" shape="1057.20,1751.60 1054.75,1751.95 1053.00,1753.00 1051.95,1754.75 1051.60,1757.20"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="13.89" length="14.40" shape="1057.20,1751.60 1042.80,1751.60"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="8.00" length="4.07" shape="1057.20,1751.60 1053.35,1751.05 1053.20,1750.96"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="8.00" length="10.13" shape="1053.20,1750.96 1050.60,1749.40 1048.95,1746.65 1048.40,1742.80"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="6.51" length="9.03" shape="1051.60,1742.80 1051.95,1745.25 1053.00,1747.00 1054.75,1748.05 1057.20,1748.40"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" speed="13.89" length="14.40" shape="1051.60,1742.80 1051.60,1757.20"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="8.00" length="4.07" shape="1051.60,1742.80 1051.05,1746.65 1050.96,1746.80"/>
    </edge>
    <edge id=":D5_14" function="internal">
        <lane id=":D5_14_0" index="0" speed="8.00" length="10.13" shape="1050.96,1746.80 1049.40,1749.40 1046.65,1751.05 1042.80,1751.60"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="6.51" length="9.03" shape="1042.80,1748.40 1045.25,1748.05 1047.00,1747.00 1048.05,1745.25 1048.40,1742.80"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" speed="13.89" length="14.40" shape="1042.80,1748.40 1057.20,1748.40"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="8.00" length="4.07" shape="1042.80,1748.40 1046.65,1748.95 1046.80,1749.04"/>
    </edge>
    <edge id=":D5_15" function="internal">
        <lane id=":D5_15_0" index="0" speed="8.00" length="10.13" shape="1046.80,1749.04 1049.40,1750.60 1051.05,1753.35 1051.60,1757.20"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="6.51" length="9.03" shape="1048.40,2107.20 1048.05,2104.75 1047.00,2103.00 1045.25,2101.95 1042.80,2101.60"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="13.89" length="14.40" shape="1048.40,2107.20 1048.40,2092.80"/>
    </edge>
    <edge id=":D6_2" function="internal">
        <lane id=":D6_2_0" index="0" speed="8.00" length="4.07" shape="1048.40,2107.20 1048.95,2103.35 1049.04,2103.20"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" speed="8.00" length="10.13" shape="1049.04,2103.20 1050.60,2100.60 1053.35,2098.95 1057.20,2098.40"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="6.51" length="9.03" shape="1057.20,2101.60 1054.75,2101.95 1053.00,2103.00 1051.95,2104.75 1051.60,2107.20"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="13.89" length="14.40" shape="1057.20,2101.60 1042.80,2101.60"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="8.00" length="4.07" shape="1057.20,2101.60 1053.35,2101.05 1053.20,2100.96"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" speed="8.00" length="10.13" shape="1053.20,2100.96 1050.60,2099.40 1048.95,2096.65 1048.40,2092.80"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" speed="6.51" length="9.03" shape="1051.60,2092.80 1051.95,2095.25 1053.00,2097.00 1054.75,2098.05 1057.20,2098.40"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" speed="13.89" length="14.40" shape="1051.60,2092.80 1051.60,2107.20"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="8.00" length="4.07" shape="1051.60,2092.80 1051.05,2096.65 1050.96,2096.80"/>
    </edge>
    <edge id=":D6_14" function="internal">
        <lane id=":D6_14_0" index="0" speed="8.00" length="10.13" shape="1050.96,2096.80 1049.40,2099.40 1046.65,2101.05 1042.80,2101.60"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="6.51" length="9.03" shape="1042.80,2098.40 1045.25,2098.05 1047.00,2097.00 1048.05,2095.25 1048.40,2092.80"/>
    </edge>
    <edge id=":D6_10" function="internal">
        <lane id=":D6_10_0" index="0" speed="13.89" length="14.40" shape="1042.80,2098.40 1057.20,2098.40"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="8.00" length="4.07" shape="1042.80,2098.40 1046.65,2098.95 1046.80,2099.04"/>
    </edge>
    <edge id=":D6_15" function="internal">
        <lane id=":D6_15_0" index="0" speed="8.00" length="10.13" shape="1046.80,2099.04 1049.40,2100.60 1051.05,2103.35 1051.60,2107.20"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" speed="6.51" length="9.03" shape="1048.40,2457.20 1048.05,2454.75 1047.00,2453.00 1045.25,2451.95 1042.80,2451.60"/>
    </edge>
    <edge id=":D7_1" function="internal">
        <lane id=":D7_1_0" index="0" speed="13.89" length="14.40" shape="1048.40,2457.20 1048.40,2442.80"/>
    </edge>
    <edge id=":D7_2" function="internal">
        <lane id=":D7_2_0" index="0" speed="8.00" length="4.07" shape="1048.40,2457.20 1048.95,2453.35 1049.04,2453.20"/>
    </edge>
    <edge id=":D7_12" function="internal">
        <lane id=":D7_12_0" index="0" speed="8.00" length="10.13" shape="1049.04,2453.20 1050.60,2450.60 1053.35,2448.95 1057.20,2448.40"/>
    </edge>
    <edge id=":D7_3" function="internal">
        <lane id=":D7_3_0" index="0" speed="6.51" length="9.03" shape="1057.20,2451.60 1054.75,2451.95 1053.00,2453.00 1051.95,2454.75 1051.60,2457.20"/>
    </edge>
    <edge id=":D7_4" function="internal">
        <lane id=":D7_4_0" index="0" speed="13.89" length="14.40" shape="1057.20,2451.60 1042.80,2451.60"/>
    </edge>
    <edge id=":D7_5" function="internal">
        <lane id=":D7_5_0" index="0" speed="8.00" length="4.07" shape="1057.20,2451.60 1053.35,2451.05 1053.20,2450.96"/>
    </edge>
    <edge id=":D7_13" function="internal">
        <lane id=":D7_13_0" index="0" speed="8.00" length="10.13" shape="1053.20,2450.96 1050.60,2449.40 1048.95,2446.65 1048.40,2442.80"/>
    </edge>
    <edge id=":D7_6" function="internal">
        <lane id=":D7_6_0" index="0" speed="6.51" length="9.03" shape="1051.60,2442.80 1051.95,2445.25 1053.00,2447.00 1054.75,2448.05 1057.20,2448.40"/>
    </edge>
    <edge id=":D7_7" function="internal">
        <lane id=":D7_7_0" index="0" speed="13.89" length="14.40" shape="1051.60,2442.80 1051.60,2457.20"/>
    </edge>
    <edge id=":D7_8" function="internal">
        <lane id=":D7_8_0" index="0" speed="8.00" length="4.07" shape="1051.60,2442.80 1051.05,2446.65 1050.96,2446.80"/>
    </edge>
    <edge id=":D7_14" function="internal">
        <lane id=":D7_14_0" index="0" speed="8.00" length="10.13" shape="1050.96,2446.80 1049.40,2449.40 1046.65,2451.05 1042.80,2451.60"/>
    </edge>
    <edge id=":D7_9" function="internal">
        <lane id=":D7_9_0" index="0" speed="6.51" length="9.03" shape="1042.80,2448.40 1045.25,2448.05 1047.00,2447.00 1048.05,2445.25 1048.40,2442.80"/>
    </edge>
    <edge id=":D7_10" function="internal">
        <lane id=":D7_10_0" index="0" speed="13.89" length="14.40" shape="1042.80,2448.40 1057.20,2448.40"/>
    </edge>
    <edge id=":D7_11" function="internal">
        <lane id=":D7_11_0" index="0" speed="8.00" length="4.07" shape="1042.80,2448.40 1046.65,2448.95 1046.80,2449.04"/>
    </edge>
    <edge id=":D7_15" function="internal">
        <lane id=":D7_15_0" index="0" speed="8.00" length="10.13" shape="1046.80,2449.04 1049.40,2450.60 1051.05,2453.35 1051.60,2457.20"/>
    </edge>
    <edge id=":D8_0" function="internal">
        <lane id=":D8_0_0" index="0" speed="6.51" length="9.03" shape="1048.40,2807.20 1048.05,2804.75 1047.00,2803.00 1045.25,2801.95 1042.80,2801.60"/>
    </edge>
    <edge id=":D8_1" function="internal">
        <lane id=":D8_1_0" index="0" speed="13.89" length="14.40" shape="1048.40,2807.20 1048.40,2792.80"/>
    </edge>
    <edge id=":D8_2" function="internal">
        <lane id=":D8_2_0" index="0" speed="8.00" length="4.07" shape="1048.40,2807.20 1048.95,2803.35 1049.04,2803.20"/>
    </edge>
    <edge id=":D8_12" function="internal">
        <lane id=":D8_12_0" index="0" speed="8.00" length="10.13" shape="1049.04,2803.20 1050.60,2800.60 1053.35,2798.95 1057.20,2798.40"/>
    </edge>
    <edge id=":D8_3" function="internal">
        <lane id=":D8_3_0" index="0" speed="6.51" length="9.03" shape="1057.20,2801.60 1054.75,2801.95 1053.00,2803.00 1051.95,2804.75 1051.60,2807.20"/>
    </edge>
    <edge id=":D8_4" function="internal">
        <lane id=":D8_4_0" index="0" speed="13.89" length="14.40" shape="1057.20,2801.60 1042.80,2801.60"/>
    </edge>
    <edge id=":D8_5" function="internal">
        <lane id=":D8_5_0" index="0" speed="8.00" length="4.07" shape="1057.20,2801.60 1053.35,2801.05 1053.20,2800.96"/>
    </edge>
    <edge id=":D8_13" function="internal">
        <lane id=":D8_13_0" index="0" speed="8.00" length="10.13" shape="1053.20,2800.96 1050.60,2799.40 1048.95,2796.65 1048.40,2792.80"/>
    </edge>
    <edge id=":D8_6" function="internal">
        <lane id=":D8_6_0" index="0" speed="6.51" length="9.03" shape="1051.60,2792.80 1051.95,2795.25 1053.00,2797.00 1054.75,2798.05 1057.20,2798.40"/>
    </edge>
    <edge id=":D8_7" function="internal">
        <lane id=":D8_7_0" index="0" speed="13.89" length="14.40" shape="1051.60,2792.80 1051.60,2807.20"/>
    </edge>
    <edge id=":D8_8" function="internal">
        <lane id=":D8_8_0" index="0" speed="8.00" length="4.07" shape="1051.60,2792.80 1051.05,2796.65 1050.96,2796.80"/>
    </edge>
    <edge id=":D8_14" function="internal">
        <lane id=":D8_14_0" index="0" speed="8.00" length="10.13" shape="1050.96,2796.80 1049.40,2799.40 1046.65,2801.05 1042.80,2801.60"/>
    </edge>
    <edge id=":D8_9" function="internal">
        <lane id=":D8_9_0" index="0" speed="6.51" length="9.03" shape="1042.80,2798.40 1045.25,2798.05 1047.00,2797.00 1048.05,2795.25 1048.40,2792.80"/>
    </edge>
    <edge id=":D8_10" function="internal">
        <lane id=":D8_10_0" index="0" speed="13.89" length="14.40" shape="1042.80,2798.40 1057.20,2798.40"/>
    </edge>
    <edge id=":D8_11" function="internal">
        <lane id=":D8_11_0" index="0" speed="8.00" length="4.07" shape="1042.80,2798.40 1046.65,2798.95 1046.80,2799.04"/>
    </edge>
    <edge id=":D8_15" function="internal">
        <lane id=":D8_15_0" index="0" speed="8.00" length="10.13" shape="1046.80,2799.04 1049.40,2800.60 1051.05,2803.35 1051.60,2807.20"/>
    </edge>
    <edge id=":D9_0" function="internal">
        <lane id=":D9_0_0" index="0" speed="13.89" length="14.40" shape="1057.20,3151.60 1042.80,3151.60"/>
    </edge>
    <edge id=":D9_1" function="internal">
        <lane id=":D9_1_0" index="0" speed="8.00" length="4.07" shape="1057.20,3151.60 1053.35,3151.05 1053.20,3150.96"/>
    </edge>
    <edge id=":D9_6" function="internal">
        <lane id=":D9_6_0" index="0" speed="8.00" length="10.13" shape="1053.20,3150.96 1050.60,3149.40 1048.95,3146.65 1048.40,3142.80"/>
    </edge>
    <edge id=":D9_2" function="internal">
        <lane id=":D9_2_0" index="0" speed="6.51" length="9.03" shape="1051.60,3142.80 1051.95,3145.25 1053.00,3147.00 1054.75,3148.05 1057.20,3148.40"/>
    </edge>
    <edge id=":D9_3" function="internal">
        <lane id=":D9_3_0" index="0" speed="8.00" length="14.19" shape="1051.60,3142.80 1051.05,3146.65 1049.40,3149.40 1046.65,3151.05 1042.80,3151.60"/>
    </edge>
    <edge id=":D9_4" function="internal">
        <lane id=":D9_4_0" index="0" speed="6.51" length="9.03" shape="1042.80,3148.40 1045.25,3148.05 1047.00,3147.00 1048.05,3145.25 1048.40,3142.80"/>
    </edge>
    <edge id=":D9_5" function="internal">
        <lane id=":D9_5_0" index="0" speed="13.89" length="14.40" shape="1042.80,3148.40 1057.20,3148.40"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="1398.40,7.20 1398.05,4.75 1397.00,3.00 1395.25,1.95 1392.80,1.60"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="8.00" length="14.19" shape="1398.40,7.20 1398.95,3.35 1400.60,0.60 1403.35,-1.05 1407.20,-1.60"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="6.51" length="9.03" shape="1407.20,1.60 1404.75,1.95 1403.00,3.00 1401.95,4.75 1401.60,7.20"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="13.89" length="14.40" shape="1407.20,1.60 1392.80,1.60"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="13.89" length="14.40" shape="1392.80,-1.60 1407.20,-1.60"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="8.00" length="4.07" shape="1392.80,-1.60 1396.65,-1.05 1396.80,-0.96"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="8.00" length="10.13" shape="1396.80,-0.96 1399.40,0.60 1401.05,3.35 1401.60,7.20"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="1398.40,357.20 1398.05,354.75 1397.00,353.00 1395.25,351.95 1392.80,351.60"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="14.40" shape="1398.40,357.20 1398.40,342.80"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="8.00" length="4.07" shape="1398.40,357.20 1398.95,353.35 1399.04,353.20"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="8.00" length="10.13" shape="1399.04,353.20 1400.60,350.60 1403.35,348.95 1407.20,348.40"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="6.51" length="9.03" shape="1407.20,351.60 1404.75,351.95 1403.00,353.00 1401.95,354.75 1401.60,357.20"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="13.89" length="14.40" shape="1407.20,351.60 1392.80,351.60"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="8.00" length="4.07" shape="1407.20,351.60 1403.35,351.05 1403.20,350.96"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="8.00" length="10.13" shape="1403.20,350.96 1400.60,349.40 1398.95,346.65 1398.40,342.80"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="6.51" length="9.03" shape="1401.60,342.80 1401.95,345.25 1403.00,347.00 1404.75,348.05 1407.20,348.40"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="13.89" length="14.40" shape="1401.60,342.80 1401.60,357.20"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="8.00" length="4.07" shape="1401.60,342.80 1401.05,346.65 1400.96,346.80"/>
    </edge>
    <edge id=":E1_14" function="internal">
        <lane id=":E1_14_0" index="0" speed="8.00" length="10.13" shape="1400.96,346.80 1399.40,349.40 1396.65,351.05 1392.80,351.60"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="6.51" length="9.03" shape="1392.80,348.40 1395.25,348.05 1397.00,347.00 1398.05,345.25 1398.40,342.80"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" speed="13.89" length="14.40" shape="1392.80,348.40 1407.20,348.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="8.00" length="4.07" shape="1392.80,348.40 1396.65,348.95 1396.80,349.04"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="8.00" length="10.13" shape="1396.80,349.04 1399.40,350.60 1401.05,353.35 1401.60,357.20"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="1398.40,707.20 1398.05,704.75 1397.00,703.00 1395.25,701.95 1392.80,701.60"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="14.40" shape="1398.40,707.20 1398.40,692.80"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="8.00" length="4.07" shape="1398.40,707.20 1398.95,703.35 1399.04,703.20"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="8.00" length="10.13" shape="1399.04,703.20 1400.60,700.60 1403.35,698.95 1407.20,698.40"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="6.51" length="9.03" shape="1407.20,701.60 1404.75,701.95 1403.00,703.00 1401.95,704.75 1401.60,707.20"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="13.89" length="14.40" shape="1407.20,701.60 1392.80,701.60"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="8.00" length="4.07" shape="1407.20,701.60 1403.35,701.05 1403.20,700.96"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="8.00" length="10.13" shape="1403.20,700.96 1400.60,699.40 1398.95,696.65 1398.40,692.80"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="6.51" length="9.03" shape="1401.60,692.80 1401.95,695.25 1403.00,697.00 1404.75,698.05 1407.20,698.40"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="13.89" length="14.40" shape="1401.60,692.80 1401.60,707.20"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="8.00" length="4.07" shape="1401.60,692.80 1401.05,696.65 1400.96,696.80"/>
    </edge>
    <edge id=":E2_14" function="internal">
        <lane id=":E2_14_0" index="0" speed="8.00" length="10.13" shape="1400.96,696.80 1399.40,699.40 1396.65,701.05 1392.80,701.60"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="6.51" length="9.03" shape="1392.80,698.40 1395.25,698.05 1397.00,697.00 1398.05,695.25 1398.40,692.80"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" speed="13.89" length="14.40" shape="1392.80,698.40 1407.20,698.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="8.00" length="4.07" shape="1392.80,698.40 1396.65,698.95 1396.80,699.04"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="8.00" length="10.13" shape="1396.80,699.04 1399.40,700.60 1401.05,703.35 1401.60,707.20"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="1398.40,1057.20 1398.05,1054.75 1397.00,1053.00 1395.25,1051.95 1392.80,1051.60"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="14.40" shape="1398.40,1057.20 1398.40,1042.80"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" speed="8.00" length="4.07" shape="1398.40,1057.20 1398.95,1053.35 1399.04,1053.20"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="8.00" length="10.13" shape="1399.04,1053.20 1400.60,1050.60 1403.35,1048.95 1407.20,1048.40"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="6.51" length="9.03" shape="1407.20,1051.60 1404.75,1051.95 1403.00,1053.00 1401.95,1054.75 1401.60,1057.20"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="13.89" length="14.40" shape="1407.20,1051.60 1392.80,1051.60"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="8.00" length="4.07" shape="1407.20,1051.60 1403.35,1051.05 1403.20,1050.96"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="8.00" length="10.13" shape="1403.20,1050.96 1400.60,1049.40 1398.95,1046.65 1398.40,1042.80"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="6.51" length="9.03" shape="1401.60,1042.80 1401.95,1045.25 1403.00,1047.00 1404.75,1048.05 1407.20,1048.40"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="13.89" length="14.40" shape="1401.60,1042.80 1401.60,1057.20"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="8.00" length="4.07" shape="1401.60,1042.80 1401.05,1046.65 1400.96,1046.80"/>
    </edge>
    <edge id=":E3_14" function="internal">
        <lane id=":E3_14_0" index="0" speed="8.00" length="10.13" shape="1400.96,1046.80 1399.40,1049.40 1396.65,1051.05 1392.80,1051.60"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="6.51" length="9.03" shape="1392.80,1048.40 1395.25,1048.05 1397.00,1047.00 1398.05,1045.25 1398.40,1042.80"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="13.89" length="14.40" shape="1392.80,1048.40 1407.20,1048.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="8.00" length="4.07" shape="1392.80,1048.40 1396.65,1048.95 1396.80,1049.04"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="8.00" length="10.13" shape="1396.80,1049.04 1399.40,1050.60 1401.05,1053.35 1401.60,1057.20"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" shape="1398.40,1407.20 1398.05,1404.75 1397.00,1403.00 1395.25,1401.95 1392.80,1401.60"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="14.40" shape="1398.40,1407.20 1398.40,1392.80"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="8.00" length="4.07" shape="1398.40,1407.20 1398.95,1403.35 1399.04,1403.20"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="8.00" length="10.13" shape="1399.04,1403.20 1400.60,1400.60 1403.35,1398.95 1407.20,1398.40"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="6.51" length="9.03" shape="1407.20,1401.60 1404.75,1401.95 1403.00,1403.00 1401.95,1404.75 1401.60,1407.20"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="13.89" length="14.40" shape="1407.20,1401.60 1392.80,1401.60"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="8.00" length="4.07" shape="1407.20,1401.60 1403.35,1401.05 1403.20,1400.96"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="8.00" length="10.13" shape="1403.20,1400.96 1400.60,1399.40 1398.95,1396.65 1398.40,1392.80"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="6.51" length="9.03" shape="1401.60,1392.80 1401.95,1395.25 1403.00,1397.00 1404.75,1398.05 1407.20,1398.40"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="13.89" length="14.40" shape="1401.60,1392.80 1401.60,1407.20"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="8.00" length="4.07" shape="1401.60,1392.80 1401.05,1396.65 1400.96,1396.80"/>
    </edge>
    <edge id=":E4_14" function="internal">
        <lane id=":E4_14_0" index="0" speed="8.00" length="10.13" shape="1400.96,1396.80 1399.40,1399.40 1396.65,1401.05 1392.80,1401.60"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="6.51" length="9.03" shape="1392.80,1398.40 1395.25,1398.05 1397.00,1397.00 1398.05,1395.25 1398.40,1392.80"/>
    </edge>
    <edge id=":E4_10" function="internal">
        <lane id=":E4_10_0" index="0" speed="13.89" length="14.40" shape="1392.80,1398.40 1407.20,1398.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="8.00" length="4.07" shape="1392.80,1398.40 1396.65,1398.95 1396.80,1399.04"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="8.00" length="10.13" shape="1396.80,1399.04 1399.40,1400.60 1401.05,1403.35 1401.60,1407.20"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="6.51" length="9.03" shape="1398.40,1757.20 1398.05,1754.75 1397.00,1753.00 1395.25,1751.95 1392.80,1751.60"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" speed="13.89" length="14.40" shape="1398.40,1757.20 1398.40,1742.80"/>
    </edge>
    <edge id=":E5_2" function="internal">
        <lane id=":E5_2_0" index="0" speed="8.00" length="4.07" shape="1398.40,1757.20 1398.95,1753.35 1399.04,1753.20"/>
    </edge>
    <edge id=":E5_12" function="internal">
        <lane id=":E5_12_0" index="0" speed="8.00" length="10.13" shape="1399.04,1753.20 1400.60,1750.60 1403.35,1748.95 1407.20,1748.40"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="6.51" length="9.03" shape="1407.20,1751.60 1404.75,1751.95 1403.00,1753.00 1401.95,1754.75 1401.60,1757.20"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="13.89" length="14.40" shape="1407.20,1751.60 1392.80,1751.60"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="8.00" length="4.07" shape="1407.20,1751.60 1403.35,1751.05 1403.20,1750.96"/>
    </edge>
    <edge id=":E5_13" function="internal">
        <lane id=":E5_13_0" index="0" speed="8.00" length="10.13" shape="1403.20,1750.96 1400.60,1749.40 1398.95,1746.65 1398.40,1742.80"/>
    </edge>
    <edge id=":E5_6" function="internal">
        <lane id=":E5_6_0" index="0" speed="6.51" length="9.03" shape="1401.60,1742.80 1401.95,1745.25 1403.00,1747.00 1404.75,1748.05 1407.20,1748.40"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" speed="13.89" length="14.40" shape="1401.60,1742.80 1401.60,1757.20"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="8.00" length="4.07" shape="1401.60,1742.80 1401.05,1746.65 1400.96,1746.80"/>
    </edge>
    <edge id=":E5_14" function="internal">
        <lane id=":E5_14_0" index="0" speed="8.00" length="10.13" shape="1400.96,1746.80 1399.40,1749.40 1396.65,1751.05 1392.80,1751.60"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" speed="6.51" length="9.03" shape="1392.80,1748.40 1395.25,1748.05 1397.00,1747.00 1398.05,1745.25 1398.40,1742.80"/>
    </edge>
    <edge id=":E5_10" function="internal">
        <lane id=":E5_10_0" index="0" speed="13.89" length="14.40" shape="1392.80,1748.40 1407.20,1748.40"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" speed="8.00" length="4.07" shape="1392.80,1748.40 1396.65,1748.95 1396.80,1749.04"/>
    </edge>
    <edge id=":E5_15" function="internal">
        <lane id=":E5_15_0" index="0" speed="8.00" length="10.13" shape="1396.80,1749.04 1399.40,1750.60 1401.05,1753.35 1401.60,1757.20"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="6.51" length="9.03" shape="1398.40,2107.20 1398.05,2104.75 1397.00,2103.00 1395.25,2101.95 1392.80,2101.60"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="13.89" length="14.40" shape="1398.40,2107.20 1398.40,2092.80"/>
    </edge>
    <edge id=":E6_2" function="internal">
        <lane id=":E6_2_0" index="0" speed="8.00" length="4.07" shape="1398.40,2107.20 1398.95,2103.35 1399.04,2103.20"/>
    </edge>
    <edge id=":E6_12" function="internal">
        <lane id=":E6_12_0" index="0" speed="8.00" length="10.13" shape="1399.04,2103.20 1400.60,2100.60 1403.35,2098.95 1407.20,2098.40"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="6.51" length="9.03" shape="1407.20,2101.60 1404.75,2101.95 1403.00,2103.00 1401.95,2104.75 1401.60,2107.20"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="13.89" length="14.40" shape="1407.20,2101.60 1392.80,2101.60"/>
    </edge>
    <edge id=":E6_5" function="internal">
        <lane id=":E6_5_0" index="0" speed="8.00" length="4.07" shape="1407.20,2101.60 1403.35,2101.05 1403.20,2100.96"/>
    </edge>
    <edge id=":E6_13" function="internal">
        <lane id=":E6_13_0" index="0" speed="8.00" length="10.13" shape="1403.20,2100.96 1400.60,2099.40 1398.95,2096.65 1398.40,2092.80"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" speed="6.51" length="9.03" shape="1401.60,2092.80 1401.95,2095.25 1403.00,2097.00 1404.75,2098.05 1407.20,2098.40"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" speed="13.89" length="14.40" shape="1401.60,2092.80 1401.60,2107.20"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="8.00" length="4.07" shape="1401.60,2092.80 1401.05,2096.65 1400.96,2096.80"/>
    </edge>
    <edge id=":E6_14" function="internal">
        <lane id=":E6_14_0" index="0" speed="8.00" length="10.13" shape="1400.96,2096.80 1399.40,2099.40 1396.65,2101.05 1392.80,2101.60"/>
    </edge>
    <edge id=":E6_9" function="internal">
        <lane id=":E6_9_0" index="0" speed="6.51" length="9.03" shape="1392.80,2098.40 1395.25,2098.05 1397.00,2097.00 1398.05,2095.25 1398.40,2092.80"/>
    </edge>
    <edge id=":E6_10" function="internal">
        <lane id=":E6_10_0" index="0" speed="13.89" length="14.40" shape="1392.80,2098.40 1407.20,2098.40"/>
    </edge>
    <edge id=":E6_11" function="internal">
        <lane id=":E6_11_0" index="0" speed="8.00" length="4.07" shape="1392.80,2098.40 1396.65,2098.95 1396.80,2099.04"/>
    </edge>
    <edge id=":E6_15" function="internal">
        <lane id=":E6_15_0" index="0" speed="8.00" length="10.13" shape="1396.80,2099.04 1399.40,2100.60 1401.05,2103.35 1401.60,2107.20"/>
    </edge>
    <edge id=":E7_0" function="internal">
        <lane id=":E7_0_0" index="0" speed="6.51" length="9.03" shape="1398.40,2457.20 1398.05,2454.75 1397.00,2453.00 1395.25,2451.95 1392.80,2451.60"/>
    </edge>
    <edge id=":E7_1" function="internal">
        <lane id=":E7_1_0" index="0" speed="13.89" length="14.40" shape="1398.40,2457.20 1398.40,2442.80"/>
    </edge>
    <edge id=":E7_2" function="internal">
        <lane id=":E7_2_0" index="0" speed="8.00" length="4.07" shape="1398.40,2457.20 1398.95,2453.35 1399.04,2453.20"/>
    </edge>
    <edge id=":E7_12" function="internal">
        <lane id=":E7_12_0" index="0" speed="8.00" length="10.13" shape="1399.04,2453.20 1400.60,2450.60 1403.35,2448.95 1407.20,2448.40"/>
    </edge>
    <edge id=":E7_3" function="internal">
        <lane id=":E7_3_0" index="0" speed="6.51" length="9.03" shape="1407.20,2451.60 1404.75,2451.95 1403.00,2453.00 1401.95,2454.75 1401.60,2457.20"/>
    </edge>
    <edge id=":E7_4" function="internal">
        <lane id=":E7_4_0" index="0" speed="13.89" length="14.40" shape="1407.20,2451.60 1392.80,2451.60"/>
    </edge>
    <edge id=":E7_5" function="internal">
        <lane id=":E7_5_0" index="0" speed="8.00" length="4.07" shape="1407.20,2451.60 1403.35,2451.05 1403.20,2450.96"/>
    </edge>
    <edge id=":E7_13" function="internal">
        <lane id=":E7_13_0" index="0" speed="8.00" length="10.13" shape="1403.20,2450.96 1400.60,2449.40 1398.95,2446.65 1398.40,2442.80"/>
    </edge>
    <edge id=":E7_6" function="internal">
        <lane id=":E7_6_0" index="0" speed="6.51" length="9.03" shape="1401.60,2442.80 1401.95,2445.25 1403.00,2447.00 1404.75,2448.05 1407.20,2448.40"/>
    </edge>
    <edge id=":E7_7" function="internal">
        <lane id=":E7_7_0" index="0" speed="13.89" length="14.40" shape="1401.60,2442.80 1401.60,2457.20"/>
    </edge>
    <edge id=":E7_8" function="internal">
        <lane id=":E7_8_0" index="0" speed="8.00" length="4.07" shape="1401.60,2442.80 1401.05,2446.65 1400.96,2446.80"/>
    </edge>
    <edge id=":E7_14" function="internal">
        <lane id=":E7_14_0" index="0" speed="8.00" length="10.13" shape="1400.96,2446.80 1399.40,2449.40 1396.65,2451.05 1392.80,2451.60"/>
    </edge>
    <edge id=":E7_9" function="internal">
        <lane id=":E7_9_0" index="0" speed="6.51" length="9.03" shape="1392.80,2448.40 1395.25,2448.05 1397.00,2447.00 1398.05,2445.25 1398.40,2442.80"/>
    </edge>
    <edge id=":E7_10" function="internal">
        <lane id=":E7_10_0" index="0" speed="13.89" length="14.40" shape="1392.80,2448.40 1407.20,2448.40"/>
    </edge>
    <edge id=":E7_11" function="internal">
        <lane id=":E7_11_0" index="0" speed="8.00" length="4.07" shape="1392.80,2448.40 1396.65,2448.95 1396.80,2449.04"/>
    </edge>
    <edge id=":E7_15" function="internal">
        <lane id=":E7_15_0" index="0" speed="8.00" length="10.13" shape="1396.80,2449.04 1399.40,2450.60 1401.05,2453.35 1401.60,2457.20"/>
    </edge>
    <edge id=":E8_0" function="internal">
        <lane id=":E8_0_0" index="0" speed="6.51" length="9.03" shape="1398.40,2807.20 1398.05,2804.75 1397.00,2803.00 1395.25,2801.95 1392.80,2801.60"/>
    </edge>
    <edge id=":E8_1" function="internal">
        <lane id=":E8_1_0" index="0" speed="13.89" length="14.40" shape="1398.40,2807.20 1398.40,2792.80"/>
    </edge>
    <edge id=":E8_2" function="internal">
        <lane id=":E8_2_0" index="0" speed="8.00" length="4.07" shape="1398.40,2807.20 1398.95,2803.35 1399.04,2803.20"/>
    </edge>
    <edge id=":E8_12" function="internal">
        <lane id=":E8_12_0" index="0" speed="8.00" length="10.13" shape="1399.04,2803.20 1400.60,2800.60 1403.35,2798.95 1407.20,2798.40"/>
    </edge>
    <edge id=":E8_3" function="internal">
        <lane id=":E8_3_0" index="0" speed="6.51" length="9.03" shape="1407.20,2801.60 1404.75,2801.95 1403.00,2803.00 1401.95,2804.75 1401.60,2807.20"/>
    </edge>
    <edge id=":E8_4" function="internal">
        <lane id=":E8_4_0" index="0" speed="13.89" length="14.40" shape="1407.20,2801.60 1392.80,2801.60"/>
    </edge>
    <edge id=":E8_5" function="internal">
        <lane id=":E8_5_0" index="0" speed="8.00" length="4.07" shape="1407.20,2801.60 1403.35,2801.05 1403.20,2800.96"/>
    </edge>
    <edge id=":E8_13" function="internal">
        <lane id=":E8_13_0" index="0" speed="8.00" length="10.13" shape="1403.20,2800.96 1400.60,2799.40 1398.95,2796.65 1398.40,2792.80"/>
    </edge>
    <edge id=":E8_6" function="internal">
        <lane id=":E8_6_0" index="0" speed="6.51" length="9.03" shape="1401.60,2792.80 1401.95,2795.25 1403.00,2797.00 1404.75,2798.05 1407.20,2798.40"/>
    </edge>
    <edge id=":E8_7" function="internal">
        <lane id=":E8_7_0" index="0" speed="13.89" length="14.40" shape="1401.60,2792.80 1401.60,2807.20"/>
    </edge>
    <edge id=":E8_8" function="internal">
        <lane id=":E8_8_0" index="0" speed="8.00" length="4.07" shape="1401.60,2792.80 1401.05,2796.65 1400.96,2796.80"/>
    </edge>
    <edge id=":E8_14" function="internal">
        <lane id=":E8_14_0" index="0" speed="8.00" length="10.13" shape="1400.96,2796.80 1399.40,2799.40 1396.65,2801.05 1392.80,2801.60"/>
    </edge>
    <edge id=":E8_9" function="internal">
        <lane id=":E8_9_0" index="0" speed="6.51" length="9.03" shape="1392.80,2798.40 1395.25,2798.05 1397.00,2797.00 1398.05,2795.25 1398.40,2792.80"/>
    </edge>
    <edge id=":E8_10" function="internal">
        <lane id=":E8_10_0" index="0" speed="13.89" length="14.40" shape="1392.80,2798.40 1407.20,2798.40"/>
    </edge>
    <edge id=":E8_11" function="internal">
        <lane id=":E8_11_0" index="0" speed="8.00" length="4.07" shape="1392.80,2798.40 1396.65,2798.95 1396.80,2799.04"/>
    </edge>
    <edge id=":E8_15" function="internal">
        <lane id=":E8_15_0" index="0" speed="8.00" length="10.13" shape="1396.80,2799.04 1399.40,2800.60 1401.05,2803.35 1401.60,2807.20"/>
    </edge>
    <edge id=":E9_0" function="internal">
        <lane id=":E9_0_0" index="0" speed="13.89" length="14.40" shape="1407.20,3151.60 1392.80,3151.60"/>
    </edge>
    <edge id=":E9_1" function="internal">
        <lane id=":E9_1_0" index="0" speed="8.00" length="4.07" shape="1407.20,3151.60 1403.35,3151.05 1403.20,3150.96"/>
    </edge>
    <edge id=":E9_6" function="internal">
        <lane id=":E9_6_0" index="0" speed="8.00" length="10.13" shape="1403.20,3150.96 1400.60,3149.40 1398.95,3146.65 1398.40,3142.80"/>
    </edge>
    <edge id=":E9_2" function="internal">
        <lane id=":E9_2_0" index="0" speed="6.51" length="9.03" shape="1401.60,3142.80 1401.95,3145.25 1403.00,3147.00 1404.75,3148.05 1407.20,3148.40"/>
    </edge>
    <edge id=":E9_3" function="internal">
        <lane id=":E9_3_0" index="0" speed="8.00" length="14.19" shape="1401.60,3142.80 1401.05,3146.65 1399.40,3149.40 1396.65,3151.05 1392.80,3151.60"/>
    </edge>
    <edge id=":E9_4" function="internal">
        <lane id=":E9_4_0" index="0" speed="6.51" length="9.03" shape="1392.80,3148.40 1395.25,3148.05 1397.00,3147.00 1398.05,3145.25 1398.40,3142.80"/>
    </edge>
    <edge id=":E9_5" function="internal">
        <lane id=":E9_5_0" index="0" speed="13.89" length="14.40" shape="1392.80,3148.40 1407.20,3148.40"/>
    </edge>
    <edge id=":F0_0" function="internal">
        <lane id=":F0_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,7.20 1748.05,4.75 1747.00,3.00 1745.25,1.95 1742.80,1.60"/>
    </edge>
    <edge id=":F0_1" function="internal">
        <lane id=":F0_1_0" index="0" speed="8.00" length="14.19" shape="1748.40,7.20 1748.95,3.35 1750.60,0.60 1753.35,-1.05 1757.20,-1.60"/>
    </edge>
    <edge id=":F0_2" function="internal">
        <lane id=":F0_2_0" index="0" speed="6.51" length="9.03" shape="1757.20,1.60 1754.75,1.95 1753.00,3.00 1751.95,4.75 1751.60,7.20"/>
    </edge>
    <edge id=":F0_3" function="internal">
        <lane id=":F0_3_0" index="0" speed="13.89" length="14.40" shape="1757.20,1.60 1742.80,1.60"/>
    </edge>
    <edge id=":F0_4" function="internal">
        <lane id=":F0_4_0" index="0" speed="13.89" length="14.40" shape="1742.80,-1.60 1757.20,-1.60"/>
    </edge>
    <edge id=":F0_5" function="internal">
        <lane id=":F0_5_0" index="0" speed="8.00" length="4.07" shape="1742.80,-1.60 1746.65,-1.05 1746.80,-0.96"/>
    </edge>
    <edge id=":F0_6" function="internal">
        <lane id=":F0_6_0" index="0" speed="8.00" length="10.13" shape="1746.80,-0.96 1749.40,0.60 1751.05,3.35 1751.60,7.20"/>
    </edge>
    <edge id=":F1_0" function="internal">
        <lane id=":F1_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,357.20 1748.05,354.75 1747.00,353.00 1745.25,351.95 1742.80,351.60"/>
    </edge>
    <edge id=":F1_1" function="internal">
        <lane id=":F1_1_0" index="0" speed="13.89" length="14.40" shape="1748.40,357.20 1748.40,342.80"/>
    </edge>
    <edge id=":F1_2" function="internal">
        <lane id=":F1_2_0" index="0" speed="8.00" length="4.07" shape="1748.40,357.20 1748.95,353.35 1749.04,353.20"/>
    </edge>
    <edge id=":F1_12" function="internal">
        <lane id=":F1_12_0" index="0" speed="8.00" length="10.13" shape="1749.04,353.20 1750.60,350.60 1753.35,348.95 1757.20,348.40"/>
    </edge>
    <edge id=":F1_3" function="internal">
        <lane id=":F1_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,351.60 1754.75,351.95 1753.00,353.00 1751.95,354.75 1751.60,357.20"/>
    </edge>
    <edge id=":F1_4" function="internal">
        <lane id=":F1_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,351.60 1742.80,351.60"/>
    </edge>
    <edge id=":F1_5" function="internal">
        <lane id=":F1_5_0" index="0" speed="8.00" length="4.07" shape="1757.20,351.60 1753.35,351.05 1753.20,350.96"/>
    </edge>
    <edge id=":F1_13" function="internal">
        <lane id=":F1_13_0" index="0" speed="8.00" length="10.13" shape="1753.20,350.96 1750.60,349.40 1748.95,346.65 1748.40,342.80"/>
    </edge>
    <edge id=":F1_6" function="internal">
        <lane id=":F1_6_0" index="0" speed="6.51" length="9.03" shape="1751.60,342.80 1751.95,345.25 1753.00,347.00 1754.75,348.05 1757.20,348.40"/>
    </edge>
    <edge id=":F1_7" function="internal">
        <lane id=":F1_7_0" index="0" speed="13.89" length="14.40" shape="1751.60,342.80 1751.60,357.20"/>
    </edge>
    <edge id=":F1_8" function="internal">
        <lane id=":F1_8_0" index="0" speed="8.00" length="4.07" shape="1751.60,342.80 1751.05,346.65 1750.96,346.80"/>
    </edge>
    <edge id=":F1_14" function="internal">
        <lane id=":F1_14_0" index="0" speed="8.00" length="10.13" shape="1750.96,346.80 1749.40,349.40 1746.65,351.05 1742.80,351.60"/>
    </edge>
    <edge id=":F1_9" function="internal">
        <lane id=":F1_9_0" index="0" speed="6.51" length="9.03" shape="1742.80,348.40 1745.25,348.05 1747.00,347.00 1748.05,345.25 1748.40,342.80"/>
    </edge>
    <edge id=":F1_10" function="internal">
        <lane id=":F1_10_0" index="0" speed="13.89" length="14.40" shape="1742.80,348.40 1757.20,348.40"/>
    </edge>
    <edge id=":F1_11" function="internal">
        <lane id=":F1_11_0" index="0" speed="8.00" length="4.07" shape="1742.80,348.40 1746.65,348.95 1746.80,349.04"/>
    </edge>
    <edge id=":F1_15" function="internal">
        <lane id=":F1_15_0" index="0" speed="8.00" length="10.13" shape="1746.80,349.04 1749.40,350.60 1751.05,353.35 1751.60,357.20"/>
    </edge>
    <edge id=":F2_0" function="internal">
        <lane id=":F2_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,707.20 1748.05,704.75 1747.00,703.00 1745.25,701.95 1742.80,701.60"/>
    </edge>
    <edge id=":F2_1" function="internal">
        <lane id=":F2_1_0" index="0" speed="13.89" length="14.40" shape="1748.40,707.20 1748.40,692.80"/>
    </edge>
    <edge id=":F2_2" function="internal">
        <lane id=":F2_2_0" index="0" speed="8.00" length="4.07" shape="1748.40,707.20 1748.95,703.35 1749.04,703.20"/>
    </edge>
    <edge id=":F2_12" function="internal">
        <lane id=":F2_12_0" index="0" speed="8.00" length="10.13" shape="1749.04,703.20 1750.60,700.60 1753.35,698.95 1757.20,698.40"/>
    </edge>
    <edge id=":F2_3" function="internal">
        <lane id=":F2_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,701.60 1754.75,701.95 1753.00,703.00 1751.95,704.75 1751.60,707.20"/>
    </edge>
    <edge id=":F2_4" function="internal">
        <lane id=":F2_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,701.60 1742.80,701.60"/>
    </edge>
    <edge id=":F2_5" function="internal">
        <lane id=":F2_5_0" index="0" speed="8.00" length="4.07" shape="1757.20,701.60 1753.35,701.05 1753.20,700.96"/>
    </edge>
    <edge id=":F2_13" function="internal">
        <lane id=":F2_13_0" index="0" speed="8.00" length="10.13" shape="1753.20,700.96 1750.60,699.40 1748.95,696.65 1748.40,692.80"/>
    </edge>
    <edge id=":F2_6" function="internal">
        <lane id=":F2_6_0" index="0" speed="6.51" length="9.03" shape="1751.60,692.80 1751.95,695.25 1753.00,697.00 1754.75,698.05 1757.20,698.40"/>
    </edge>
    <edge id=":F2_7" function="internal">
        <lane id=":F2_7_0" index="0" speed="13.89" length="14.40" shape="1751.60,692.80 1751.60,707.20"/>
    </edge>
    <edge id=":F2_8" function="internal">
        <lane id=":F2_8_0" index="0" speed="8.00" length="4.07" shape="1751.60,692.80 1751.05,696.65 1750.96,696.80"/>
    </edge>
    <edge id=":F2_14" function="internal">
        <lane id=":F2_14_0" index="0" speed="8.00" length="10.13" shape="1750.96,696.80 1749.40,699.40 1746.65,701.05 1742.80,701.60"/>
    </edge>
    <edge id=":F2_9" function="internal">
        <lane id=":F2_9_0" index="0" speed="6.51" length="9.03" shape="1742.80,698.40 1745.25,698.05 1747.00,697.00 1748.05,695.25 1748.40,692.80"/>
    </edge>
    <edge id=":F2_10" function="internal">
        <lane id=":F2_10_0" index="0" speed="13.89" length="14.40" shape="1742.80,698.40 1757.20,698.40"/>
    </edge>
    <edge id=":F2_11" function="internal">
        <lane id=":F2_11_0" index="0" speed="8.00" length="4.07" shape="1742.80,698.40 1746.65,698.95 1746.80,699.04"/>
    </edge>
    <edge id=":F2_15" function="internal">
        <lane id=":F2_15_0" index="0" speed="8.00" length="10.13" shape="1746.80,699.04 1749.40,700.60 1751.05,703.35 1751.60,707.20"/>
    </edge>
    <edge id=":F3_0" function="internal">
        <lane id=":F3_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1057.20 1748.05,1054.75 1747.00,1053.00 1745.25,1051.95 1742.80,1051.60"/>
    </edge>
    <edge id=":F3_1" function="internal">
        <lane id=":F3_1_0" index="0" speed="13.89" length="14.40" shape="1748.40,1057.20 1748.40,1042.80"/>
    </edge>
    <edge id=":F3_2" function="internal">
        <lane id=":F3_2_0" index="0" speed="8.00" length="4.07" shape="1748.40,1057.20 1748.95,1053.35 1749.04,1053.20"/>
    </edge>
    <edge id=":F3_12" function="internal">
        <lane id=":F3_12_0" index="0" speed="8.00" length="10.13" shape="1749.04,1053.20 1750.60,1050.60 1753.35,1048.95 1757.20,1048.40"/>
    </edge>
    <edge id=":F3_3" function="internal">
        <lane id=":F3_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,1051.60 1754.75,1051.95 1753.00,1053.00 1751.95,1054.75 1751.60,1057.20"/>
    </edge>
    <edge id=":F3_4" function="internal">
        <lane id=":F3_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,1051.60 1742.80,1051.60"/>
    </edge>
    <edge id=":F3_5" function="internal">
        <lane id=":F3_5_0" index="0" speed="8.00" length="4.07" shape="1757.20,1051.60 1753.35,1051.05 1753.20,1050.96"/>
    </edge>
    <edge id=":F3_13" function="internal">
        <lane id=":F3_13_0" index="0" speed="8.00" length="10.13" shape="1753.20,1050.96 1750.60,1049.40 1748.95,1046.65 1748.40,1042.80"/>
    </edge>
    <edge id=":F3_6" function="internal">
        <lane id=":F3_6_0" index="0" speed="6.51" length="9.03" shape="1751.60,1042.80 1751.95,1045.25 1753.00,1047.00 1754.75,1048.05 1757.20,1048.40"/>
    </edge>
    <edge id=":F3_7" function="internal">
        <lane id=":F3_7_0" index="0" speed="13.89" length="14.40" shape="1751.60,1042.80 1751.60,1057.20"/>
    </edge>
    <edge id=":F3_8" function="internal">
        <lane id=":F3_8_0" index="0" speed="8.00" length="4.07" shape="1751.60,1042.80 1751.05,1046.65 1750.96,1046.80"/>
    </edge>
    <edge id=":F3_14" function="internal">
        <lane id=":F3_14_0" index="0" speed="8.00" length="10.13" shape="1750.96,1046.80 1749.40,1049.40 1746.65,1051.05 1742.80,1051.60"/>
    </edge>
    <edge id=":F3_9" function="internal">
        <lane id=":F3_9_0" index="0" speed="6.51" length="9.03" shape="1742.80,1048.40 1745.25,1048.05 1747.00,1047.00 1748.05,1045.25 1748.40,1042.80"/>
    </edge>
    <edge id=":F3_10" function="internal">
        <lane id=":F3_10_0" index="0" speed="13.89" length="14.40" shape="1742.80,1048.40 1757.20,1048.40"/>
    </edge>
    <edge id=":F3_11" function="internal">
        <lane id=":F3_11_0" index="0" speed="8.00" length="4.07" shape="1742.80,1048.40 1746.65,1048.95 1746.80,1049.04"/>
    </edge>
    <edge id=":F3_15" function="internal">
        <lane id=":F3_15_0" index="0" speed="8.00" length="10.13" shape="1746.80,1049.04 1749.40,1050.60 1751.05,1053.35 1751.60,1057.20"/>
    </edge>
    <edge id=":F4_0" function="internal">
        <lane id=":F4_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1407.20 1748.05,1404.75 1747.00,1403.00 1745.25,1401.95 1742.80,1401.60"/>
    </edge>
    <edge id=":F4_1" function="internal">
        <lane id=":F4_1_0" index="0" speed="13.89" length="14.40" shape="1748.40,1407.20 1748.40,1392.80"/>
    </edge>
    <edge id=":F4_2" function="internal">
        <lane id=":F4_2_0" index="0" speed="8.00" length="4.07" shape="1748.40,1407.20 1748.95,1403.35 1749.04,1403.20"/>
    </edge>
    <edge id=":F4_12" function="internal">
        <lane id=":F4_12_0" index="0" speed="8.00" length="10.13" shape="1749.04,1403.20 1750.60,1400.60 1753.35,1398.95 1757.20,1398.40"/>
    </edge>
    <edge id=":F4_3" function="internal">
        <lane id=":F4_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,1401.60 1754.75,1401.95 1753.00,1403.00 1751.95,1404.75 1751.60,1407.20"/>
    </edge>
    <edge id=":F4_4" function="internal">
        <lane id=":F4_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,1401.60 1742.80,1401.60"/>
    </edge>
    <edge id=":F4_5" function="internal">
        <lane id=":F4_5_0" index="0" speed="8.00" length="4.07" shape="1757.20,1401.60 1753.35,1401.05 1753.20,1400.96"/>
    </edge>
    <edge id=":F4_13" function="internal">
        <lane id=":F4_13_0" index="0" speed="8.00" length="10.13" shape="1753.20,1400.96 1750.60,1399.40 1748.95,1396.65 1748.40,1392.80"/>
    </edge>
    <edge id=":F4_6" function="internal">
        <lane id=":F4_6_0" index="0" speed="6.51" length="9.03" shape="1751.60,1392.80 1751.95,1395.25 1753.00,1397.00 1754.75,1398.05 1757.20,1398.40"/>
    </edge>
    <edge id=":F4_7" function="internal">
        <lane id=":F4_7_0" index="0" speed="13.89" length="14.40" shape="1751.60,1392.80 1751.60,1407.20"/>
    </edge>
    <edge id=":F4_8" function="internal">
        <lane id=":F4_8_0" index="0" speed="8.00" length="4.07" shape="1751.60,1392.80 1751.05,1396.65 1750.96,1396.80"/>
    </edge>
    <edge id=":F4_14" function="internal">
        <lane id=":F4_14_0" index="0" speed="8.00" length="10.13" shape="1750.96,1396.80 1749.40,1399.40 1746.65,1401.05 1742.80,1401.60"/>
    </edge>
    <edge id=":F4_9" function="internal">
        <lane id=":F4_9_0" index="0" speed="6.51" length="9.03" shape="1742.80,1398.40 1745.25,1398.05 1747.00,1397.00 1748.05,1395.25 1748.40,1392.80"/>
    </edge>
    <edge id=":F4_10" function="internal">
        <lane id=":F4_10_0" index="0" speed="13.89" length="14.40" shape="1742.80,1398.40 1757.20,1398.40"/>
    </edge>
    <edge id=":F4_11" function="internal">
        <lane id=":F4_11_0" index="0" speed="8.00" length="4.07" shape="1742.80,1398.40 1746.65,1398.95 1746.80,1399.04"/>
    </edge>
    <edge id=":F4_15" function="internal">
        <lane id=":F4_15_0" index="0" speed="8.00" length="10.13" shape="1746.80,1399.04 1749.40,1400.60 1751.05,1403.35 1751.60,1407.20"/>
    </edge>
    <edge id=":F5_0" function="internal">
        <lane id=":F5_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,1757.20 1748.05,1754.75 1747.00,1753.00 1745.25,1751.95 1742.80,1751.60"/>
    </edge>
    <edge id=":F5_1" function="internal">
        <lane id=":F5_1_0" index="0" speed="13.89" length="14.40" shape="1748.40,1757.20 1748.40,1742.80"/>
    </edge>
    <edge id=":F5_2" function="internal">
        <lane id=":F5_2_0" index="0" speed="8.00" length="4.07" shape="1748.40,1757.20 1748.95,1753.35 1749.04,1753.20"/>
    </edge>
    <edge id=":F5_12" function="internal">
        <lane id=":F5_12_0" index="0" speed="8.00" length="10.13" shape="1749.04,1753.20 1750.60,1750.60 1753.35,1748.95 1757.20,1748.40"/>
    </edge>
    <edge id=":F5_3" function="internal">
        <lane id=":F5_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,1751.60 1754.75,1751.95 1753.00,1753.00 1751.95,1754.75 1751.60,1757.20"/>
    </edge>
    <edge id=":F5_4" function="internal">
        <lane id=":F5_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,1751.60 1742.80,1751.60"/>
    </edge>
    <edge id=":F5_5" function="internal">
        <lane id=":F5_5_0" index="0" speed="8.00" length="4.07" shape="1757.20,1751.60 1753.35,1751.05 1753.20,1750.96"/>
    </edge>
    <edge id=":F5_13" function="internal">
        <lane id=":F5_13_0" index="0" speed="8.00" length="10.13" shape="1753.20,1750.96 1750.60,1749.40 1748.95,1746.65 1748.40,1742.80"/>
    </edge>
    <edge id=":F5_6" function="internal">
        <lane id=":F5_6_0" index="0" speed="6.51" length="9.03" shape="1751.60,1742.80 1751.95,1745.25 1753.00,1747.00 1754.75,1748.05 1757.20,1748.40"/>
    </edge>
    <edge id=":F5_7" function="internal">
        <lane id=":F5_7_0" index="0" speed="13.89" length="14.40" shape="1751.60,1742.80 1751.60,1757.20"/>
    </edge>
    <edge id=":F5_8" function="internal">
        <lane id=":F5_8_0" index="0" speed="8.00" length="4.07" shape="1751.60,1742.80 1751.05,1746.65 1750.96,1746.80"/>
    </edge>
    <edge id=":F5_14" function="internal">
        <lane id=":F5_14_0" index="0" speed="8.00" length="10.13" shape="1750.96,1746.80 1749.40,1749.40 1746.65,1751.05 1742.80,1751.60"/>
    </edge>
    <edge id=":F5_9" function="internal">
        <lane id=":F5_9_0" index="0" speed="6.51" length="9.03" shape="1742.80,1748.40 1745.25,1748.05 1747.00,1747.00 1748.05,1745.25 1748.40,1742.80"/>
    </edge>
    <edge id=":F5_10" function="internal">
        <lane id=":F5_10_0" index="0" speed="13.89" length="14.40" shape="1742.80,1748.40 1757.20,1748.40"/>
    </edge>
    <edge id=":F5_11" function="internal">
        <lane id=":F5_11_0" index="0" speed="8.00" length="4.07" shape="1742.80,1748.40 1746.65,1748.95 1746.80,1749.04"/>
    </edge>
    <edge id=":F5_15" function="internal">
        <lane id=":F5_15_0" index="0" speed="8.00" length="10.13" shape="1746.80,1749.04 1749.40,1750.60 1751.05,1753.35 1751.60,1757.20"/>
    </edge>
    <edge id=":F6_0" function="internal">
        <lane id=":F6_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,2107.20 1748.05,2104.75 1747.00,2103.00 1745.25,2101.95 1742.80,2101.60"/>
    </edge>
    <edge id=":F6_1" function="internal">
        <lane id=":F6_1_0" index="0" speed="13.89" length="14.40" shape="1748.40,2107.20 1748.40,2092.80"/>
    </edge>
    <edge id=":F6_2" function="internal">
        <lane id=":F6_2_0" index="0" speed="8.00" length="4.07" shape="1748.40,2107.20 1748.95,2103.35 1749.04,2103.20"/>
    </edge>
    <edge id=":F6_12" function="internal">
        <lane id=":F6_12_0" index="0" speed="8.00" length="10.13" shape="1749.04,2103.20 1750.60,2100.60 1753.35,2098.95 1757.20,2098.40"/>
    </edge>
    <edge id=":F6_3" function="internal">
        <lane id=":F6_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,2101.60 1754.75,2101.95 1753.00,2103.00 1751.95,2104.75 1751.60,2107.20"/>
    </edge>
    <edge id=":F6_4" function="internal">
        <lane id=":F6_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,2101.60 1742.80,2101.60"/>
    </edge>
    <edge id=":F6_5" function="internal">
        <lane id=":F6_5_0" index="0" speed="8.00" length="4.07" shape="1757.20,2101.60 1753.35,2101.05 1753.20,2100.96"/>
    </edge>
    <edge id=":F6_13" function="internal">
        <lane id=":F6_13_0" index="0" speed="8.00" length="10.13" shape="1753.20,2100.96 1750.60,2099.40 1748.95,2096.65 1748.40,2092.80"/>
    </edge>
    <edge id=":F6_6" function="internal">
        <lane id=":F6_6_0" index="0" speed="6.51" length="9.03" shape="1751.60,2092.80 1751.95,2095.25 1753.00,2097.00 1754.75,2098.05 1757.20,2098.40"/>
    </edge>
    <edge id=":F6_7" function="internal">
        <lane id=":F6_7_0" index="0" speed="13.89" length="14.40" shape="1751.60,2092.80 1751.60,2107.20"/>
    </edge>
    <edge id=":F6_8" function="internal">
        <lane id=":F6_8_0" index="0" speed="8.00" length="4.07" shape="1751.60,2092.80 1751.05,2096.65 1750.96,2096.80"/>
    </edge>
    <edge id=":F6_14" function="internal">
        <lane id=":F6_14_0" index="0" speed="8.00" length="10.13" shape="1750.96,2096.80 1749.40,2099.40 1746.65,2101.05 1742.80,2101.60"/>
    </edge>
    <edge id=":F6_9" function="internal">
        <lane id=":F6_9_0" index="0" speed="6.51" length="9.03" shape="1742.80,2098.40 1745.25,2098.05 1747.00,2097.00 1748.05,2095.25 1748.40,2092.80"/>
    </edge>
    <edge id=":F6_10" function="internal">
        <lane id=":F6_10_0" index="0" speed="13.89" length="14.40" shape="1742.80,2098.40 1757.20,2098.40"/>
    </edge>
    <edge id=":F6_11" function="internal">
        <lane id=":F6_11_0" index="0" speed="8.00" length="4.07" shape="1742.80,2098.40 1746.65,2098.95 1746.80,2099.04"/>
    </edge>
    <edge id=":F6_15" function="internal">
        <lane id=":F6_15_0" index="0" speed="8.00" length="10.13" shape="1746.80,2099.04 1749.40,2100.60 1751.05,2103.35 1751.60,2107.20"/>
    </edge>
    <edge id=":F7_0" function="internal">
        <lane id=":F7_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,2457.20 1748.05,2454.75 1747.00,2453.00 1745.25,2451.95 1742.80,2451.60"/>
    </edge>
    <edge id=":F7_1" function="internal">
        <lane id=":F7_1_0" index="0" speed="13.89" length="14.40" shape="1748.40,2457.20 1748.40,2442.80"/>
    </edge>
    <edge id=":F7_2" function="internal">
        <lane id=":F7_2_0" index="0" speed="8.00" length="4.07" shape="1748.40,2457.20 1748.95,2453.35 1749.04,2453.20"/>
    </edge>
    <edge id=":F7_12" function="internal">
        <lane id=":F7_12_0" index="0" speed="8.00" length="10.13" shape="1749.04,2453.20 1750.60,2450.60 1753.35,2448.95 1757.20,2448.40"/>
    </edge>
    <edge id=":F7_3" function="internal">
        <lane id=":F7_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,2451.60 1754.75,2451.95 1753.00,2453.00 1751.95,2454.75 1751.60,2457.20"/>
    </edge>
    <edge id=":F7_4" function="internal">
        <lane id=":F7_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,2451.60 1742.80,2451.60"/>
    </edge>
    <edge id=":F7_5" function="internal">
        <lane id=":F7_5_0" index="0" speed="8.00" length="4.07" shape="1757.20,2451.60 1753.35,2451.05 1753.20,2450.96"/>
    </edge>
    <edge id=":F7_13" function="internal">
        <lane id=":F7_13_0" index="0" speed="8.00" length="10.13" shape="1753.20,2450.96 1750.60,2449.40 1748.95,2446.65 1748.40,2442.80"/>
    </edge>
    <edge id=":F7_6" function="internal">
        <lane id=":F7_6_0" index="0" speed="6.51" length="9.03" shape="1751.60,2442.80 1751.95,2445.25 1753.00,2447.00 1754.75,2448.05 1757.20,2448.40"/>
    </edge>
    <edge id=":F7_7" function="internal">
        <lane id=":F7_7_0" index="0" speed="13.89" length="14.40" shape="1751.60,2442.80 1751.60,2457.20"/>
    </edge>
    <edge id=":F7_8" function="internal">
        <lane id=":F7_8_0" index="0" speed="8.00" length="4.07" shape="1751.60,2442.80 1751.05,2446.65 1750.96,2446.80"/>
    </edge>
    <edge id=":F7_14" function="internal">
        <lane id=":F7_14_0" index="0" speed="8.00" length="10.13" shape="1750.96,2446.80 1749.40,2449.40 1746.65,2451.05 1742.80,2451.60"/>
    </edge>
    <edge id=":F7_9" function="internal">
        <lane id=":F7_9_0" index="0" speed="6.51" length="9.03" shape="1742.80,2448.40 1745.25,2448.05 1747.00,2447.00 1748.05,2445.25 1748.40,2442.80"/>
    </edge>
    <edge id=":F7_10" function="internal">
        <lane id=":F7_10_0" index="0" speed="13.89" length="14.40" shape="1742.80,2448.40 1757.20,2448.40"/>
    </edge>
    <edge id=":F7_11" function="internal">
        <lane id=":F7_11_0" index="0" speed="8.00" length="4.07" shape="1742.80,2448.40 1746.65,2448.95 1746.80,2449.04"/>
    </edge>
    <edge id=":F7_15" function="internal">
        <lane id=":F7_15_0" index="0" speed="8.00" length="10.13" shape="1746.80,2449.04 1749.40,2450.60 1751.05,2453.35 1751.60,2457.20"/>
    </edge>
    <edge id=":F8_0" function="internal">
        <lane id=":F8_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,2807.20 1748.05,2804.75 1747.00,2803.00 1745.25,2801.95 1742.80,2801.60"/>
    </edge>
    <edge id=":F8_1" function="internal">
        <lane id=":F8_1_0" index="0" speed="13.89" length="14.40" shape="1748.40,2807.20 1748.40,2792.80"/>
    </edge>
    <edge id=":F8_2" function="internal">
        <lane id=":F8_2_0" index="0" speed="8.00" length="4.07" shape="1748.40,2807.20 1748.95,2803.35 1749.04,2803.20"/>
    </edge>
    <edge id=":F8_12" function="internal">
        <lane id=":F8_12_0" index="0" speed="8.00" length="10.13" shape="1749.04,2803.20 1750.60,2800.60 1753.35,2798.95 1757.20,2798.40"/>
    </edge>
    <edge id=":F8_3" function="internal">
        <lane id=":F8_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,2801.60 1754.75,2801.95 1753.00,2803.00 1751.95,2804.75 1751.60,2807.20"/>
    </edge>
    <edge id=":F8_4" function="internal">
        <lane id=":F8_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,2801.60 1742.80,2801.60"/>
    </edge>
    <edge id=":F8_5" function="internal">
        <lane id=":F8_5_0" index="0" speed="8.00" length="4.07" shape="1757.20,2801.60 1753.35,2801.05 1753.20,2800.96"/>
    </edge>
    <edge id=":F8_13" function="internal">
        <lane id=":F8_13_0" index="0" speed="8.00" length="10.13" shape="1753.20,2800.96 1750.60,2799.40 1748.95,2796.65 1748.40,2792.80"/>
    </edge>
    <edge id=":F8_6" function="internal">
        <lane id=":F8_6_0" index="0" speed="6.51" length="9.03" shape="1751.60,2792.80 1751.95,2795.25 1753.00,2797.00 1754.75,2798.05 1757.20,2798.40"/>
    </edge>
    <edge id=":F8_7" function="internal">
        <lane id=":F8_7_0" index="0" speed="13.89" length="14.40" shape="1751.60,2792.80 1751.60,2807.20"/>
    </edge>
    <edge id=":F8_8" function="internal">
        <lane id=":F8_8_0" index="0" speed="8.00" length="4.07" shape="1751.60,2792.80 1751.05,2796.65 1750.96,2796.80"/>
    </edge>
    <edge id=":F8_14" function="internal">
        <lane id=":F8_14_0" index="0" speed="8.00" length="10.13" shape="1750.96,2796.80 1749.40,2799.40 1746.65,2801.05 1742.80,2801.60"/>
    </edge>
    <edge id=":F8_9" function="internal">
        <lane id=":F8_9_0" index="0" speed="6.51" length="9.03" shape="1742.80,2798.40 1745.25,2798.05 1747.00,2797.00 1748.05,2795.25 1748.40,2792.80"/>
    </edge>
    <edge id=":F8_10" function="internal">
        <lane id=":F8_10_0" index="0" speed="13.89" length="14.40" shape="1742.80,2798.40 1757.20,2798.40"/>
    </edge>
    <edge id=":F8_11" function="internal">
        <lane id=":F8_11_0" index="0" speed="8.00" length="4.07" shape="1742.80,2798.40 1746.65,2798.95 1746.80,2799.04"/>
    </edge>
    <edge id=":F8_15" function="internal">
        <lane id=":F8_15_0" index="0" speed="8.00" length="10.13" shape="1746.80,2799.04 1749.40,2800.60 1751.05,2803.35 1751.60,2807.20"/>
    </edge>
    <edge id=":F9_0" function="internal">
        <lane id=":F9_0_0" index="0" speed="13.89" length="14.40" shape="1757.20,3151.60 1742.80,3151.60"/>
    </edge>
    <edge id=":F9_1" function="internal">
        <lane id=":F9_1_0" index="0" speed="8.00" length="4.07" shape="1757.20,3151.60 1753.35,3151.05 1753.20,3150.96"/>
    </edge>
    <edge id=":F9_6" function="internal">
        <lane id=":F9_6_0" index="0" speed="8.00" length="10.13" shape="1753.20,3150.96 1750.60,3149.40 1748.95,3146.65 1748.40,3142.80"/>
    </edge>
    <edge id=":F9_2" function="internal">
        <lane id=":F9_2_0" index="0" speed="6.51" length="9.03" shape="1751.60,3142.80 1751.95,3145.25 1753.00,3147.00 1754.75,3148.05 1757.20,3148.40"/>
    </edge>
    <edge id=":F9_3" function="internal">
        <lane id=":F9_3_0" index="0" speed="8.00" length="14.19" shape="1751.60,3142.80 1751.05,3146.65 1749.40,3149.40 1746.65,3151.05 1742.80,3151.60"/>
    </edge>
    <edge id=":F9_4" function="internal">
        <lane id=":F9_4_0" index="0" speed="6.51" length="9.03" shape="1742.80,3148.40 1745.25,3148.05 1747.00,3147.00 1748.05,3145.25 1748.40,3142.80"/>
    </edge>
    <edge id=":F9_5" function="internal">
        <lane id=":F9_5_0" index="0" speed="13.89" length="14.40" shape="1742.80,3148.40 1757.20,3148.40"/>
    </edge>
    <edge id=":G0_0" function="internal">
        <lane id=":G0_0_0" index="0" speed="6.51" length="9.03" shape="2098.40,7.20 2098.05,4.75 2097.00,3.00 2095.25,1.95 2092.80,1.60"/>
    </edge>
    <edge id=":G0_1" function="internal">
        <lane id=":G0_1_0" index="0" speed="8.00" length="14.19" shape="2098.40,7.20 2098.95,3.35 2100.60,0.60 2103.35,-1.05 2107.20,-1.60"/>
    </edge>
    <edge id=":G0_2" function="internal">
        <lane id=":G0_2_0" index="0" speed="6.51" length="9.03" shape="2107.20,1.60 2104.75,1.95 2103.00,3.00 2101.95,4.75 2101.60,7.20"/>
    </edge>
    <edge id=":G0_3" function="internal">
        <lane id=":G0_3_0" index="0" speed="13.89" length="14.40" shape="2107.20,1.60 2092.80,1.60"/>
    </edge>
    <edge id=":G0_4" function="internal">
        <lane id=":G0_4_0" index="0" speed="13.89" length="14.40" shape="2092.80,-1.60 2107.20,-1.60"/>
    </edge>
    <edge id=":G0_5" function="internal">
        <lane id=":G0_5_0" index="0" speed="8.00" length="4.07" shape="2092.80,-1.60 2096.65,-1.05 2096.80,-0.96"/>
    </edge>
    <edge id=":G0_6" function="internal">
        <lane id=":G0_6_0" index="0" speed="8.00" length="10.13" shape="2096.80,-0.96 2099.40,0.60 2101.05,3.35 2101.60,7.20"/>
    </edge>
    <edge id=":G1_0" function="internal">
        <lane id=":G1_0_0" index="0" speed="6.51" length="9.03" shape="2098.40,357.20 2098.05,354.75 2097.00,353.00 2095.25,351.95 2092.80,351.60"/>
    </edge>
    <edge id=":G1_1" function="internal">
        <lane id=":G1_1_0" index="0" speed="13.89" length="14.40" shape="2098.40,357.20 2098.40,342.80"/>
    </edge>
    <edge id=":G1_2" function="internal">
        <lane id=":G1_2_0" index="0" speed="8.00" length="4.07" shape="2098.40,357.20 2098.95,353.35 2099.04,353.20"/>
    </edge>
    <edge id=":G1_12" function="internal">
        <lane id=":G1_12_0" index="0" speed="8.00" length="10.13" shape="2099.04,353.20 2100.60,350.60 2103.35,348.95 2107.20,348.40"/>
    </edge>
    <edge id=":G1_3" function="internal">
        <lane id=":G1_3_0" index="0" speed="6.51" length="9.03" shape="2107.20,351.60 2104.75,351.95 2103.00,353.00 2101.95,354.75 2101.60,357.20"/>
    </edge>
    <edge id=":G1_4" function="internal">
        <lane id=":G1_4_0" index="0" speed="13.89" length="14.40" shape="2107.20,351.60 2092.80,351.60"/>
    </edge>
    <edge id=":G1_5" function="internal">
        <lane id=":G1_5_0" index="0" speed="8.00" length="4.07" shape="2107.20,351.60 2103.35,351.05 2103.20,350.96"/>
    </edge>
    <edge id=":G1_13" function="internal">
        <lane id=":G1_13_0" index="0" speed="8.00" length="10.13" shape="2103.20,350.96 2100.60,349.40 2098.95,346.65 2098.40,342.80"/>
    </edge>
    <edge id=":G1_6" function="internal">
        <lane id=":G1_6_0" index="0" speed="6.51" length="9.03" shape="2101.60,342.80 2101.95,345.25 2103.00,347.00 2104.75,348.05 2107.20,348.40"/>
    </edge>
    <edge id=":G1_7" function="internal">
        <lane id=":G1_7_0" index="0" speed="13.89" length="14.40" shape="2101.60,342.80 2101.60,357.20"/>
    </edge>
    <edge id=":G1_8" function="internal">
        <lane id=":G1_8_0" index="0" speed="8.00" length="4.07" shape="2101.60,342.80 2101.05,346.65 2100.96,346.80"/>
    </edge>
    <edge id=":G1_14" function="internal">
        <lane id=":G1_14_0" index="0" speed="8.00" length="10.13" shape="2100.96,346.80 2099.40,349.40 2096.65,351.05 2092.80,351.60"/>
    </edge>
    <edge id=":G1_9" function="internal">
        <lane id=":G1_9_0" index="0" speed="6.51" length="9.03" shape="2092.80,348.40 2095.25,348.05 2097.00,347.00 2098.05,345.25 2098.40,342.80"/>
    </edge>
    <edge id=":G1_10" function="internal">
        <lane id=":G1_10_0" index="0" speed="13.89" length="14.40" shape="2092.80,348.40 2107.20,348.40"/>
    </edge>
    <edge id=":G1_11" function="internal">
        <lane id=":G1_11_0" index="0" speed="8.00" length="4.07" shape="2092.80,348.40 2096.65,348.95 2096.80,349.04"/>
    </edge>
    <edge id=":G1_15" function="internal">
        <lane id=":G1_15_0" index="0" speed="8.00" length="10.13" shape="2096.80,349.04 2099.40,350.60 2101.05,353.35 2101.60,357.20"/>
    </edge>
    <edge id=":G2_0" function="internal">
        <lane id=":G2_0_0" index="0" speed="6.51" length="9.03" shape="2098.40,707.20 2098.05,704.75 2097.00,703.00 2095.25,701.95 2092.80,701.60"/>
    </edge>
    <edge id=":G2_1" function="internal">
        <lane id=":G2_1_0" index="0" speed="13.89" length="14.40" shape="2098.40,707.20 2098.40,692.80"/>
    </edge>
    <edge id=":G2_2" function="internal">
        <lane id=":G2_2_0" index="0" speed="8.00" length="4.07" shape="2098.40,707.20 2098.95,703.35 2099.04,703.20"/>
    </edge>
    <edge id=":G2_12" function="internal">
        <lane id=":G2_12_0" index="0" speed="8.00" length="10.13" shape="2099.04,703.20 2100.60,700.60 2103.35,698.95 2107.20,698.40"/>
    </edge>
    <edge id=":G2_3" function="internal">
        <lane id=":G2_3_0" index="0" speed="6.51" length="9.03" shape="2107.20,701.60 2104.75,701.95 2103.00,703.00 2101.95,704.75 2101.60,707.20"/>
    </edge>
    <edge id=":G2_4" function="internal">
        <lane id=":G2_4_0" index="0" speed="13.89" length="14.40" shape="2107.20,701.60 2092.80,701.60"/>
    </edge>
    <edge id=":G2_5" function="internal">
        <lane id=":G2_5_0" index="0" speed="8.00" length="4.07" shape="2107.20,701.60 2103.35,701.05 2103.20,700.96"/>
    </edge>
    <edge id=":G2_13" function="internal">
        <lane id=":G2_13_0" index="0" speed="8.00" length="10.13" shape="2103.20,700.96 2100.60,699.40 2098.95,696.65 2098.40,692.80"/>
    </edge>
    <edge id=":G2_6" function="internal">
        <lane id=":G2_6_0" index="0" speed="6.51" length="9.03" shape="2101.60,692.80 2101.95,695.25 2103.00,697.00 2104.75,698.05 2107.20,698.40"/>
    </edge>
    <edge id=":G2_7" function="internal">
        <lane id=":G2_7_0" index="0" speed="13.89" length="14.40" shape="2101.60,692.80 2101.60,707.20"/>
    </edge>
    <edge id=":G2_8" function="internal">
        <lane id=":G2_8_0" index="0" speed="8.00" length="4.07" shape="2101.60,692.80 2101.05,696.65 2100.96,696.80"/>
    </edge>
    <edge id=":G2_14" function="internal">
        <lane id=":G2_14_0" index="0" speed="8.00" length="10.13" shape="2100.96,696.80 2099.40,699.40 2096.65,701.05 2092.80,701.60"/>
    </edge>
    <edge id=":G2_9" function="internal">
        <lane id=":G2_9_0" index="0" speed="6.51" length="9.03" shape="2092.80,698.40 2095.25,698.05 2097.00,697.00 2098.05,695.25 2098.40,692.80"/>
    </edge>
    <edge id=":G2_10" function="internal">
        <lane id=":G2_10_0" index="0" speed="13.89" length="14.40" shape="2092.80,698.40 2107.20,698.40"/>
    </edge>
    <edge id=":G2_11" function="internal">
        <lane id=":G2_11_0" index="0" speed="8.00" length="4.07" shape="2092.80,698.40 2096.65,698.95 2096.80,699.04"/>
    </edge>
    <edge id=":G2_15" function="internal">
        <lane id=":G2_15_0" index="0" speed="8.00" length="10.13" shape="2096.80,699.04 2099.40,700.60 2101.05,703.35 2101.60,707.20"/>
    </edge>
    <edge id=":G3_0" function="internal">
        <lane id=":G3_0_0" index="0" speed="6.51" length="9.03" shape="2098.40,1057.20 2098.05,1054.75 2097.00,1053.00 2095.25,1051.95 2092.80,1051.60"/>
    </edge>
    <edge id=":G3_1" function="internal">
        <lane id=":G3_1_0" index="0" speed="13.89" length="14.40" shape="2098.40,1057.20 2098.40,1042.80"/>
    </edge>
    <edge id=":G3_2" function="internal">
        <lane id=":G3_2_0" index="0" speed="8.00" length="4.07" shape="2098.40,1057.20 2098.95,1053.35 2099.04,1053.20"/>
    </edge>
    <edge id=":G3_12" function="internal">
        <lane id=":G3_12_0" index="0" speed="8.00" length="10.13" shape="2099.04,1053.20 2100.60,1050.60 2103.35,1048.95 2107.20,1048.40"/>
    </edge>
    <edge id=":G3_3" function="internal">
        <lane id=":G3_3_0" index="0" speed="6.51" length="9.03" shape="2107.20,1051.60 2104.75,1051.95 2103.00,1053.00 2101.95,1054.75 2101.60,1057.20"/>
    </edge>
    <edge id=":G3_4" function="internal">
        <lane id=":G3_4_0" index="0" speed="13.89" length="14.40" shape="2107.20,1051.60 2092.80,1051.60"/>
    </edge>
    <edge id=":G3_5" function="internal">
        <lane id=":G3_5_0" index="0" speed="8.00" length="4.07" shape="2107.20,1051.60 2103.35,1051.05 2103.20,1050.96"/>
    </edge>
    <edge id=":G3_13" function="internal">
        <lane id=":G3_13_0" index="0" speed="8.00" length="10.13" shape="2103.20,1050.96 2100.60,1049.40 2098.95,1046.65 2098.40,1042.80"/>
    </edge>
    <edge id=":G3_6" function="internal">
        <lane id=":G3_6_0" index="0" speed="6.51" length="9.03" shape="2101.60,1042.80 2101.95,1045.25 2103.00,1047.00 2104.75,1048.05 2107.20,1048.40"/>
    </edge>
    <edge id=":G3_7" function="internal">
        <lane id=":G3_7_0" index="0" speed="13.89" length="14.40" shape="2101.60,1042.80 2101.60,1057.20"/>
    </edge>
    <edge id=":G3_8" function="internal">
        <lane id=":G3_8_0" index="0" speed="8.00" length="4.07" shape="2101.60,1042.80 2101.05,1046.65 2100.96,1046.80"/>
    </edge>
    <edge id=":G3_14" function="internal">
        <lane id=":G3_14_0" index="0" speed="8.00" length="10.13" shape="2100.96,1046.80 2099.40,1049.40 2096.65,1051.05 2092.80,1051.60"/>
    </edge>
    <edge id=":G3_9" function="internal">
        <lane id=":G3_9_0" index="0" speed="6.51" length="9.03" shape="2092.80,1048.40 2095.25,1048.05 2097.00,1047.00 2098.05,1045.25 2098.40,1042.80"/>
    </edge>
    <edge id=":G3_10" function="internal">
        <lane id=":G3_10_0" index="0" speed="13.89" length="14.40" shape="2092.80,1048.40 2107.20,1048.40"/>
    </edge>
    <edge id=":G3_11" function="internal">
        <lane id=":G3_11_0" index="0" speed="8.00" length="4.07" shape="2092.80,1048.40 2096.65,1048.95 2096.80,1049.04"/>
    </edge>
    <edge id=":G3_15" function="internal">
        <lane id=":G3_15_0" index="0" speed="8.00" length="10.13" shape="2096.80,1049.04 2099.40,1050.60 2101.05,1053.35 2101.60,1057.20"/>
    </edge>
    <edge id=":G4_0" function="internal">
        <lane id=":G4_0_0" index="0" speed="6.51" length="9.03" shape="2098.40,1407.20 2098.05,1404.75 2097.00,1403.00 2095.25,1401.95 2092.80,1401.60"/>
    </edge>
    <edge id=":G4_1" function="internal">
        <lane id=":G4_1_0" index="0" speed="13.89" length="14.40" shape="2098.40,1407.20 2098.40,1392.80"/>
    </edge>
    <edge id=":G4_2" function="internal">
        <lane id=":G4_2_0" index="0" speed="8.00" length="4.07" shape="2098.40,1407.20 2098.95,1403.35 2099.04,1403.20"/>
    </edge>
    <edge id=":G4_12" function="internal">
        <lane id=":G4_12_0" index="0" speed="8.00" length="10.13" shape="2099.04,1403.20 2100.60,1400.60 2103.35,1398.95 2107.20,1398.40"/>
    </edge>
    <edge id=":G4_3" function="internal">
        <lane id=":G4_3_0" index="0" speed="6.51" length="9.03" shape="2107.20,1401.60 2104.75,1401.95 2103.00,1403.00 2101.95,1404.75 2101.60,1407.20"/>
    </edge>
    <edge id=":G4_4" function="internal">
        <lane id=":G4_4_0" index="0" speed="13.89" length="14.40" shape="2107.20,1401.60 2092.80,1401.60"/>
    </edge>
    <edge id=":G4_5" function="internal">
        <lane id=":G4_5_0" index="0" speed="8.00" length="4.07" shape="2107.20,1401.60 2103.35,1401.05 2103.20,1400.96"/>
    </edge>
    <edge id=":G4_13" function="internal">
        <lane id=":G4_13_0" index="0" speed="8.00" length="10.13" shape="2103.20,1400.96 2100.60,1399.40 2098.95,1396.65 2098.40,1392.80"/>
    </edge>
    <edge id=":G4_6" function="internal">
        <lane id=":G4_6_0" index="0" speed="6.51" length="9.03" shape="2101.60,1392.80 2101.95,1395.25 2103.00,1397.00 2104.75,1398.05 2107.20,1398.40"/>
    </edge>
    <edge id=":G4_7" function="internal">
        <lane id=":G4_7_0" index="0" speed="13.89" length="14.40" shape="2101.60,1392.80 2101.60,1407.20"/>
    </edge>
    <edge id=":G4_8" function="internal">
        <lane id=":G4_8_0" index="0" speed="8.00" length="4.07" shape="2101.60,1392.80 2101.05,1396.65 2100.96,1396.80"/>
    </edge>
    <edge id=":G4_14" function="internal">
        <lane id=":G4_14_0" index="0" speed="8.00" length="10.13" shape="2100.96,1396.80 2099.40,1399.40 2096.65,1401.05 2092.80,1401.60"/>
    </edge>
    <edge id=":G4_9" function="internal">
        <lane id=":G4_9_0" index="0" speed="6.51" length="9.03" shape="2092.80,1398.40 2095.25,1398.05 2097.00,1397.00 2098.05,1395.25 2098.40,1392.80"/>
    </edge>
    <edge id=":G4_10" function="internal">
        <lane id=":G4_10_0" index="0" speed="13.89" length="14.40" shape="2092.80,1398.40 2107.20,1398.40"/>
    </edge>
    <edge id=":G4_11" function="internal">
        <lane id=":G4_11_0" index="0" speed="8.00" length="4.07" shape="2092.80,1398.40 2096.65,1398.95 2096.80,1399.04"/>
    </edge>
    <edge id=":G4_15" function="internal">
        <lane id=":G4_15_0" index="0" speed="8.00" length="10.13" shape="2096.80,1399.04 2099.40,1400.60 2101.05,1403.35 2101.60,1407.20"/>
    </edge>
    <edge id=":G5_0" function="internal">
        <lane id=":G5_0_0" index="0" speed="6.51" length="9.03" shape="2098.40,1757.20 2098.05,1754.75 2097.00,1753.00 2095.25,1751.95 2092.80,1751.60"/>
    </edge>
    <edge id=":G5_1" function="internal">
        <lane id=":G5_1_0" index="0" speed="13.89" length="14.40" shape="2098.40,1757.20 2098.40,1742.80"/>
    </edge>
    <edge id=":G5_2" function="internal">
        <lane id=":G5_2_0" index="0" speed="8.00" length="4.07" shape="2098.40,1757.20 2098.95,1753.35 2099.04,1753.20"/>
    </edge>
    <edge id=":G5_12" function="internal">
        <lane id=":G5_12_0" index="0" speed="8.00" length="10.13" shape="2099.04,1753.20 2100.60,1750.60 2103.35,1748.95 2107.20,1748.40"/>
    </edge>
    <edge id=":G5_3" function="internal">
        <lane id=":G5_3_0" index="0" speed="6.51" length="9.03" shape="2107.20,1751.60 2104.75,1751.95 2103.00,1753.00 2101.95,1754.75 2101.60,1757.20"/>
    </edge>
    <edge id=":G5_4" function="internal">
        <lane id=":G5_4_0" index="0" speed="13.89" length="14.40" shape="2107.20,1751.60 2092.80,1751.60"/>
    </edge>
    <edge id=":G5_5" function="internal">
        <lane id=":G5_5_0" index="0" speed="8.00" length="4.07" shape="2107.20,1751.60 2103.35,1751.05 2103.20,1750.96"/>
    </edge>
    <edge id=":G5_13" function="internal">
        <lane id=":G5_13_0" index="0" speed="8.00" length="10.13" shape="2103.20,1750.96 2100.60,1749.40 2098.95,1746.65 2098.40,1742.80"/>
    </edge>
    <edge id=":G5_6" function="internal">
        <lane id=":G5_6_0" index="0" speed="6.51" length="9.03" shape="2101.60,1742.80 2101.95,1745.25 2103.00,1747.00 2104.75,1748.05 2107.20,1748.40"/>
    </edge>
    <edge id=":G5_7" function="internal">
        <lane id=":G5_7_0" index="0" speed="13.89" length="14.40" shape="2101.60,1742.80 2101.60,1757.20"/>
    </edge>
    <edge id=":G5_8" function="internal">
        <lane id=":G5_8_0" index="0" speed="8.00" length="4.07" shape="2101.60,1742.80 2101.05,1746.65 2100.96,1746.80"/>
    </edge>
    <edge id=":G5_14" function="internal">
        <lane id=":G5_14_0" index="0" speed="8.00" length="10.13" shape="2100.96,1746.80 2099.40,1749.40 2096.65,1751.05 2092.80,1751.60"/>
    </edge>
    <edge id=":G5_9" function="internal">
        <lane id=":G5_9_0" index="0" speed="6.51" length="9.03" shape="2092.80,1748.40 2095.25,1748.05 2097.00,1747.00 2098.05,1745.25 2098.40,1742.80"/>
    </edge>
    <edge id=":G5_10" function="internal">
        <lane id=":G5_10_0" index="0" speed="13.89" length="14.40" shape="2092.80,1748.40 2107.20,1748.40"/>
    </edge>
    <edge id=":G5_11" function="internal">
        <lane id=":G5_11_0" index="0" speed="8.00" length="4.07" shape="2092.80,1748.40 2096.65,1748.95 2096.80,1749.04"/>
    </edge>
    <edge id=":G5_15" function="internal">
        <lane id=":G5_15_0" index="0" speed="8.00" length="10.13" shape="2096.80,1749.04 2099.40,1750.60 2101.05,1753.35 2101.60,1757.20"/>
    </edge>
    <edge id=":G6_0" function="internal">
        <lane id=":G6_0_0" index="0" speed="6.51" length="9.03" shape="2098.40,2107.20 2098.05,2104.75 2097.00,2103.00 2095.25,2101.95 2092.80,2101.60"/>
    </edge>
    <edge id=":G6_1" function="internal">
        <lane id=":G6_1_0" index="0" speed="13.89" length="14.40" shape="2098.40,2107.20 2098.40,2092.80"/>
    </edge>
    <edge id=":G6_2" function="internal">
        <lane id=":G6_2_0" index="0" speed="8.00" length="4.07" shape="2098.40,2107.20 2098.95,2103.35 2099.04,2103.20"/>
    </edge>
    <edge id=":G6_12" function="internal">
        <lane id=":G6_12_0" index="0" speed="8.00" length="10.13" shape="2099.04,2103.20 2100.60,2100.60 2103.35,2098.95 2107.20,2098.40"/>
    </edge>
    <edge id=":G6_3" function="internal">
        <lane id=":G6_3_0" index="0" speed="6.51" length="9.03" shape="2107.20,2101.60 2104.75,2101.95 2103.00,2103.00 2101.95,2104.75 2101.60,2107.20"/>
    </edge>
    <edge id=":G6_4" function="internal">
        <lane id=":G6_4_0" index="0" speed="13.89" length="14.40" shape="2107.20,2101.60 2092.80,2101.60"/>
    </edge>
    <edge id=":G6_5" function="internal">
        <lane id=":G6_5_0" index="0" speed="8.00" length="4.07" shape="2107.20,2101.60 2103.35,2101.05 2103.20,2100.96"/>
    </edge>
    <edge id=":G6_13" function="internal">
        <lane id=":G6_13_0" index="0" speed="8.00" length="10.13" shape="2103.20,2100.96 2100.60,2099.40 2098.95,2096.65 2098.40,2092.80"/>
    </edge>
    <edge id=":G6_6" function="internal">
        <lane id=":G6_6_0" index="0" speed="6.51" length="9.03" shape="2101.60,2092.80 2101.95,2095.25 2103.00,2097.00 2104.75,2098.05 2107.20,2098.40"/>
    </edge>
    <edge id=":G6_7" function="internal">
        <lane id=":G6_7_0" index="0" speed="13.89" length="14.40" shape="2101.60,2092.80 2101.60,2107.20"/>
    </edge>
    <edge id=":G6_8" function="internal">
        <lane id=":G6_8_0" index="0" speed="8.00" length="4.07" shape="2101.60,2092.80 2101.05,2096.65 2100.96,2096.80"/>
    </edge>
    <edge id=":G6_14" function="internal">
        <lane id=":G6_14_0" index="0" speed="8.00" length="10.13" shape="2100.96,2096.80 2099.40,2099.40 2096.65,2101.05 2092.80,2101.60"/>
    </edge>
    <edge id=":G6_9" function="internal">
        <lane id=":G6_9_0" index="0" speed="6.51" length="9.03" shape="2092.80,2098.40 2095.25,2098.05 2097.00,2097.00 2098.05,2095.25 2098.40,2092.80"/>
    </edge>
    <edge id=":G6_10" function="internal">
        <lane id=":G6_10_0" index="0" speed="13.89" length="14.40" shape="2092.80,2098.40 2107.20,2098.40"/>
    </edge>
    <edge id=":G6_11" function="internal">
        <lane id=":G6_11_0" index="0" speed="8.00" length="4.07" shape="2092.80,2098.40 2096.65,2098.95 2096.80,2099.04"/>
    </edge>
    <edge id=":G6_15" function="internal">
        <lane id=":G6_15_0" index="0" speed="8.00" length="10.13" shape="2096.80,2099.04 2099.40,2100.60 2101.05,2103.35 2101.60,2107.20"/>
    </edge>
    <edge id=":G7_0" function="internal">
        <lane id=":G7_0_0" index="0" speed="6.51" length="9.03" shape="2098.40,2457.20 2098.05,2454.75 2097.00,2453.00 2095.25,2451.95 2092.80,2451.60"/>
    </edge>
    <edge id=":G7_1" function="internal">
        <lane id=":G7_1_0" index="0" speed="13.89" length="14.40" shape="2098.40,2457.20 2098.40,2442.80"/>
    </edge>
    <edge id=":G7_2" function="internal">
        <lane id=":G7_2_0" index="0" speed="8.00" length="4.07" shape="2098.40,2457.20 2098.95,2453.35 2099.04,2453.20"/>
    </edge>
    <edge id=":G7_12" function="internal">
        <lane id=":G7_12_0" index="0" speed="8.00" length="10.13" shape="2099.04,2453.20 2100.60,2450.60 2103.35,2448.95 2107.20,2448.40"/>
    </edge>
    <edge id=":G7_3" function="internal">
        <lane id=":G7_3_0" index="0" speed="6.51" length="9.03" shape="2107.20,2451.60 2104.75,2451.95 2103.00,2453.00 2101.95,2454.75 2101.60,2457.20"/>
    </edge>
    <edge id=":G7_4" function="internal">
        <lane id=":G7_4_0" index="0" speed="13.89" length="14.40" shape="2107.20,2451.60 2092.80,2451.60"/>
    </edge>
    <edge id=":G7_5" function="internal">
        <lane id=":G7_5_0" index="0" speed="8.00" length="4.07" shape="2107.20,2451.60 2103.35,2451.05 2103.20,2450.96"/>
    </edge>
    <edge id=":G7_13" function="internal">
        <lane id=":G7_13_0" index="0" speed="8.00" length="10.13" shape="2103.20,2450.96 2100.60,2449.40 2098.95,2446.65 2098.40,2442.80"/>
    </edge>
    <edge id=":G7_6" function="internal">
        <lane id=":G7_6_0" index="0" speed="6.51" length="9.03" shape="2101.60,2442.80 2101.95,2445.25 2103.00,2447.00 2104.75,2448.05 2107.20,2448.40"/>
    </edge>
    <edge id=":G7_7" function="internal">
        <lane id=":G7_7_0" index="0" speed="13.89" length="14.40" shape="2101.60,2442.80 2101.60,2457.20"/>
    </edge>
    <edge id=":G7_8" function="internal">
        <lane id=":G7_8_0" index="0" speed="8.00" length="4.07" shape="2101.60,2442.80 2101.05,2446.65 2100.96,2446.80"/>
    </edge>
    <edge id=":G7_14" function="internal">
        <lane id=":G7_14_0" index="0" speed="8.00" length="10.13" shape="2100.96,2446.80 2099.40,2449.40 2096.65,2451.05 2092.80,2451.60"/>
    </edge>
    <edge id=":G7_9" function="internal">
        <lane id=":G7_9_0" index="0" speed="6.51" length="9.03" shape="2092.80,2448.40 2095.25,2448.05 2097.00,2447.00 2098.05,2445.25 2098.40,2442.80"/>
    </edge>
    <edge id=":G7_10" function="internal">
        <lane id=":G7_10_0" index="0" speed="13.89" length="14.40" shape="2092.80,2448.40 2107.20,2448.40"/>
    </edge>
    <edge id=":G7_11" function="internal">
        <lane id=":G7_11_0" index="0" speed="8.00" length="4.07" shape="2092.80,2448.40 2096.65,2448.95 2096.80,2449.04"/>
    </edge>
    <edge id=":G7_15" function="internal">
        <lane id=":G7_15_0" index="0" speed="8.00" length="10.13" shape="2096.80,2449.04 2099.40,2450.60 2101.05,2453.35 2101.60,2457.20"/>
    </edge>
    <edge id=":G8_0" function="internal">
        <lane id=":G8_0_0" index="0" speed="6.51" length="9.03" shape="2098.40,2807.20 2098.05,2804.75 2097.00,2803.00 2095.25,2801.95 2092.80,2801.60"/>
    </edge>
    <edge id=":G8_1" function="internal">
        <lane id=":G8_1_0" index="0" speed="13.89" length="14.40" shape="2098.40,2807.20 2098.40,2792.80"/>
    </edge>
    <edge id=":G8_2" function="internal">
        <lane id=":G8_2_0" index="0" speed="8.00" length="4.07" shape="2098.40,2807.20 2098.95,2803.35 2099.04,2803.20"/>
    </edge>
    <edge id=":G8_12" function="internal">
        <lane id=":G8_12_0" index="0" speed="8.00" length="10.13" shape="2099.04,2803.20 2100.60,2800.60 2103.35,2798.95 2107.20,2798.40"/>
    </edge>
    <edge id=":G8_3" function="internal">
        <lane id=":G8_3_0" index="0" speed="6.51" length="9.03" shape="2107.20,2801.60 2104.75,2801.95 2103.00,2803.00 2101.95,2804.75 2101.60,2807.20"/>
    </edge>
    <edge id=":G8_4" function="internal">
        <lane id=":G8_4_0" index="0" speed="13.89" length="14.40" shape="2107.20,2801.60 2092.80,2801.60"/>
    </edge>
    <edge id=":G8_5" function="internal">
        <lane id=":G8_5_0" index="0" speed="8.00" length="4.07" shape="2107.20,2801.60 2103.35,2801.05 2103.20,2800.96"/>
    </edge>
    <edge id=":G8_13" function="internal">
        <lane id=":G8_13_0" index="0" speed="8.00" length="10.13" shape="2103.20,2800.96 2100.60,2799.40 2098.95,2796.65 2098.40,2792.80"/>
    </edge>
    <edge id=":G8_6" function="internal">
        <lane id=":G8_6_0" index="0" speed="6.51" length="9.03" shape="2101.60,2792.80 2101.95,2795.25 2103.00,2797.00 2104.75,2798.05 2107.20,2798.40"/>
    </edge>
    <edge id=":G8_7" function="internal">
        <lane id=":G8_7_0" index="0" speed="13.89" length="14.40" shape="2101.60,2792.80 2101.60,2807.20"/>
    </edge>
    <edge id=":G8_8" function="internal">
        <lane id=":G8_8_0" index="0" speed="8.00" length="4.07" shape="2101.60,2792.80 2101.05,2796.65 2100.96,2796.80"/>
    </edge>
    <edge id=":G8_14" function="internal">
        <lane id=":G8_14_0" index="0" speed="8.00" length="10.13" shape="2100.96,2796.80 2099.40,2799.40 2096.65,2801.05 2092.80,2801.60"/>
    </edge>
    <edge id=":G8_9" function="internal">
        <lane id=":G8_9_0" index="0" speed="6.51" length="9.03" shape="2092.80,2798.40 2095.25,2798.05 2097.00,2797.00 2098.05,2795.25 2098.40,2792.80"/>
    </edge>
    <edge id=":G8_10" function="internal">
        <lane id=":G8_10_0" index="0" speed="13.89" length="14.40" shape="2092.80,2798.40 2107.20,2798.40"/>
    </edge>
    <edge id=":G8_11" function="internal">
        <lane id=":G8_11_0" index="0" speed="8.00" length="4.07" shape="2092.80,2798.40 2096.65,2798.95 2096.80,2799.04"/>
    </edge>
    <edge id=":G8_15" function="internal">
        <lane id=":G8_15_0" index="0" speed="8.00" length="10.13" shape="2096.80,2799.04 2099.40,2800.60 2101.05,2803.35 2101.60,2807.20"/>
    </edge>
    <edge id=":G9_0" function="internal">
        <lane id=":G9_0_0" index="0" speed="13.89" length="14.40" shape="2107.20,3151.60 2092.80,3151.60"/>
    </edge>
    <edge id=":G9_1" function="internal">
        <lane id=":G9_1_0" index="0" speed="8.00" length="4.07" shape="2107.20,3151.60 2103.35,3151.05 2103.20,3150.96"/>
    </edge>
    <edge id=":G9_6" function="internal">
        <lane id=":G9_6_0" index="0" speed="8.00" length="10.13" shape="2103.20,3150.96 2100.60,3149.40 2098.95,3146.65 2098.40,3142.80"/>
    </edge>
    <edge id=":G9_2" function="internal">
        <lane id=":G9_2_0" index="0" speed="6.51" length="9.03" shape="2101.60,3142.80 2101.95,3145.25 2103.00,3147.00 2104.75,3148.05 2107.20,3148.40"/>
    </edge>
    <edge id=":G9_3" function="internal">
        <lane id=":G9_3_0" index="0" speed="8.00" length="14.19" shape="2101.60,3142.80 2101.05,3146.65 2099.40,3149.40 2096.65,3151.05 2092.80,3151.60"/>
    </edge>
    <edge id=":G9_4" function="internal">
        <lane id=":G9_4_0" index="0" speed="6.51" length="9.03" shape="2092.80,3148.40 2095.25,3148.05 2097.00,3147.00 2098.05,3145.25 2098.40,3142.80"/>
    </edge>
    <edge id=":G9_5" function="internal">
        <lane id=":G9_5_0" index="0" speed="13.89" length="14.40" shape="2092.80,3148.40 2107.20,3148.40"/>
    </edge>
    <edge id=":H0_0" function="internal">
        <lane id=":H0_0_0" index="0" speed="6.51" length="9.03" shape="2448.40,7.20 2448.05,4.75 2447.00,3.00 2445.25,1.95 2442.80,1.60"/>
    </edge>
    <edge id=":H0_1" function="internal">
        <lane id=":H0_1_0" index="0" speed="8.00" length="14.19" shape="2448.40,7.20 2448.95,3.35 2450.60,0.60 2453.35,-1.05 2457.20,-1.60"/>
    </edge>
    <edge id=":H0_2" function="internal">
        <lane id=":H0_2_0" index="0" speed="6.51" length="9.03" shape="2457.20,1.60 2454.75,1.95 2453.00,3.00 2451.95,4.75 2451.60,7.20"/>
    </edge>
    <edge id=":H0_3" function="internal">
        <lane id=":H0_3_0" index="0" speed="13.89" length="14.40" shape="2457.20,1.60 2442.80,1.60"/>
    </edge>
    <edge id=":H0_4" function="internal">
        <lane id=":H0_4_0" index="0" speed="13.89" length="14.40" shape="2442.80,-1.60 2457.20,-1.60"/>
    </edge>
    <edge id=":H0_5" function="internal">
        <lane id=":H0_5_0" index="0" speed="8.00" length="4.07" shape="2442.80,-1.60 2446.65,-1.05 2446.80,-0.96"/>
    </edge>
    <edge id=":H0_6" function="internal">
        <lane id=":H0_6_0" index="0" speed="8.00" length="10.13" shape="2446.80,-0.96 2449.40,0.60 2451.05,3.35 2451.60,7.20"/>
    </edge>
    <edge id=":H1_0" function="internal">
        <lane id=":H1_0_0" index="0" speed="6.51" length="9.03" shape="2448.40,357.20 2448.05,354.75 2447.00,353.00 2445.25,351.95 2442.80,351.60"/>
    </edge>
    <edge id=":H1_1" function="internal">
        <lane id=":H1_1_0" index="0" speed="13.89" length="14.40" shape="2448.40,357.20 2448.40,342.80"/>
    </edge>
    <edge id=":H1_2" function="internal">
        <lane id=":H1_2_0" index="0" speed="8.00" length="4.07" shape="2448.40,357.20 2448.95,353.35 2449.04,353.20"/>
    </edge>
    <edge id=":H1_12" function="internal">
        <lane id=":H1_12_0" index="0" speed="8.00" length="10.13" shape="2449.04,353.20 2450.60,350.60 2453.35,348.95 2457.20,348.40"/>
    </edge>
    <edge id=":H1_3" function="internal">
        <lane id=":H1_3_0" index="0" speed="6.51" length="9.03" shape="2457.20,351.60 2454.75,351.95 2453.00,353.00 2451.95,354.75 2451.60,357.20"/>
    </edge>
    <edge id=":H1_4" function="internal">
        <lane id=":H1_4_0" index="0" speed="13.89" length="14.40" shape="2457.20,351.60 2442.80,351.60"/>
    </edge>
    <edge id=":H1_5" function="internal">
        <lane id=":H1_5_0" index="0" speed="8.00" length="4.07" shape="2457.20,351.60 2453.35,351.05 2453.20,350.96"/>
    </edge>
    <edge id=":H1_13" function="internal">
        <lane id=":H1_13_0" index="0" speed="8.00" length="10.13" shape="2453.20,350.96 2450.60,349.40 2448.95,346.65 2448.40,342.80"/>
    </edge>
    <edge id=":H1_6" function="internal">
        <lane id=":H1_6_0" index="0" speed="6.51" length="9.03" shape="2451.60,342.80 2451.95,345.25 2453.00,347.00 2454.75,348.05 2457.20,348.40"/>
    </edge>
    <edge id=":H1_7" function="internal">
        <lane id=":H1_7_0" index="0" speed="13.89" length="14.40" shape="2451.60,342.80 2451.60,357.20"/>
    </edge>
    <edge id=":H1_8" function="internal">
        <lane id=":H1_8_0" index="0" speed="8.00" length="4.07" shape="2451.60,342.80 2451.05,346.65 2450.96,346.80"/>
    </edge>
    <edge id=":H1_14" function="internal">
        <lane id=":H1_14_0" index="0" speed="8.00" length="10.13" shape="2450.96,346.80 2449.40,349.40 2446.65,351.05 2442.80,351.60"/>
    </edge>
    <edge id=":H1_9" function="internal">
        <lane id=":H1_9_0" index="0" speed="6.51" length="9.03" shape="2442.80,348.40 2445.25,348.05 2447.00,347.00 2448.05,345.25 2448.40,342.80"/>
    </edge>
    <edge id=":H1_10" function="internal">
        <lane id=":H1_10_0" index="0" speed="13.89" length="14.40" shape="2442.80,348.40 2457.20,348.40"/>
    </edge>
    <edge id=":H1_11" function="internal">
        <lane id=":H1_11_0" index="0" speed="8.00" length="4.07" shape="2442.80,348.40 2446.65,348.95 2446.80,349.04"/>
    </edge>
    <edge id=":H1_15" function="internal">
        <lane id=":H1_15_0" index="0" speed="8.00" length="10.13" shape="2446.80,349.04 2449.40,350.60 2451.05,353.35 2451.60,357.20"/>
    </edge>
    <edge id=":H2_0" function="internal">
        <lane id=":H2_0_0" index="0" speed="6.51" length="9.03" shape="2448.40,707.20 2448.05,704.75 2447.00,703.00 2445.25,701.95 2442.80,701.60"/>
    </edge>
    <edge id=":H2_1" function="internal">
        <lane id=":H2_1_0" index="0" speed="13.89" length="14.40" shape="2448.40,707.20 2448.40,692.80"/>
    </edge>
    <edge id=":H2_2" function="internal">
        <lane id=":H2_2_0" index="0" speed="8.00" length="4.07" shape="2448.40,707.20 2448.95,703.35 2449.04,703.20"/>
    </edge>
    <edge id=":H2_12" function="internal">
        <lane id=":H2_12_0" index="0" speed="8.00" length="10.13" shape="2449.04,703.20 2450.60,700.60 2453.35,698.95 2457.20,698.40"/>
    </edge>
    <edge id=":H2_3" function="internal">
        <lane id=":H2_3_0" index="0" speed="6.51" length="9.03" shape="2457.20,701.60 2454.75,701.95 2453.00,703.00 2451.95,704.75 2451.60,707.20"/>
    </edge>
    <edge id=":H2_4" function="internal">
        <lane id=":H2_4_0" index="0" speed="13.89" length="14.40" shape="2457.20,701.60 2442.80,701.60"/>
    </edge>
    <edge id=":H2_5" function="internal">
        <lane id=":H2_5_0" index="0" speed="8.00" length="4.07" shape="2457.20,701.60 2453.35,701.05 2453.20,700.96"/>
    </edge>
    <edge id=":H2_13" function="internal">
        <lane id=":H2_13_0" index="0" speed="8.00" length="10.13" shape="2453.20,700.96 2450.60,699.40 2448.95,696.65 2448.40,692.80"/>
    </edge>
    <edge id=":H2_6" function="internal">
        <lane id=":H2_6_0" index="0" speed="6.51" length="9.03" shape="2451.60,692.80 2451.95,695.25 2453.00,697.00 2454.75,698.05 2457.20,698.40"/>
    </edge>
    <edge id=":H2_7" function="internal">
        <lane id=":H2_7_0" index="0" speed="13.89" length="14.40" shape="2451.60,692.80 2451.60,707.20"/>
    </edge>
    <edge id=":H2_8" function="internal">
        <lane id=":H2_8_0" index="0" speed="8.00" length="4.07" shape="2451.60,692.80 2451.05,696.65 2450.96,696.80"/>
    </edge>
    <edge id=":H2_14" function="internal">
        <lane id=":H2_14_0" index="0" speed="8.00" length="10.13" shape="2450.96,696.80 2449.40,699.40 2446.65,701.05 2442.80,701.60"/>
    </edge>
    <edge id=":H2_9" function="internal">
        <lane id=":H2_9_0" index="0" speed="6.51" length="9.03" shape="2442.80,698.40 2445.25,698.05 2447.00,697.00 2448.05,695.25 2448.40,692.80"/>
    </edge>
    <edge id=":H2_10" function="internal">
        <lane id=":H2_10_0" index="0" speed="13.89" length="14.40" shape="2442.80,698.40 2457.20,698.40"/>
    </edge>
    <edge id=":H2_11" function="internal">
        <lane id=":H2_11_0" index="0" speed="8.00" length="4.07" shape="2442.80,698.40 2446.65,698.95 2446.80,699.04"/>
    </edge>
    <edge id=":H2_15" function="internal">
        <lane id=":H2_15_0" index="0" speed="8.00" length="10.13" shape="2446.80,699.04 2449.40,700.60 2451.05,703.35 2451.60,707.20"/>
    </edge>
    <edge id=":H3_0" function="internal">
        <lane id=":H3_0_0" index="0" speed="6.51" length="9.03" shape="2448.40,1057.20 2448.05,1054.75 2447.00,1053.00 2445.25,1051.95 2442.80,1051.60"/>
    </edge>
    <edge id=":H3_1" function="internal">
        <lane id=":H3_1_0" index="0" speed="13.89" length="14.40" shape="2448.40,1057.20 2448.40,1042.80"/>
    </edge>
    <edge id=":H3_2" function="internal">
        <lane id=":H3_2_0" index="0" speed="8.00" length="4.07" shape="2448.40,1057.20 2448.95,1053.35 2449.04,1053.20"/>
    </edge>
    <edge id=":H3_12" function="internal">
        <lane id=":H3_12_0" index="0" speed="8.00" length="10.13" shape="2449.04,1053.20 2450.60,1050.60 2453.35,1048.95 2457.20,1048.40"/>
    </edge>
    <edge id=":H3_3" function="internal">
        <lane id=":H3_3_0" index="0" speed="6.51" length="9.03" shape="2457.20,1051.60 2454.75,1051.95 2453.00,1053.00 2451.95,1054.75 2451.60,1057.20"/>
    </edge>
    <edge id=":H3_4" function="internal">
        <lane id=":H3_4_0" index="0" speed="13.89" length="14.40" shape="2457.20,1051.60 2442.80,1051.60"/>
    </edge>
    <edge id=":H3_5" function="internal">
        <lane id=":H3_5_0" index="0" speed="8.00" length="4.07" shape="2457.20,1051.60 2453.35,1051.05 2453.20,1050.96"/>
    </edge>
    <edge id=":H3_13" function="internal">
        <lane id=":H3_13_0" index="0" speed="8.00" length="10.13" shape="2453.20,1050.96 2450.60,1049.40 2448.95,1046.65 2448.40,1042.80"/>
    </edge>
    <edge id=":H3_6" function="internal">
        <lane id=":H3_6_0" index="0" speed="6.51" length="9.03" shape="2451.60,1042.80 2451.95,1045.25 2453.00,1047.00 2454.75,1048.05 2457.20,1048.40"/>
    </edge>
    <edge id=":H3_7" function="internal">
        <lane id=":H3_7_0" index="0" speed="13.89" length="14.40" shape="2451.60,1042.80 2451.60,1057.20"/>
    </edge>
    <edge id=":H3_8" function="internal">
        <lane id=":H3_8_0" index="0" speed="8.00" length="4.07" shape="2451.60,1042.80 2451.05,1046.65 2450.96,1046.80"/>
    </edge>
    <edge id=":H3_14" function="internal">
        <lane id=":H3_14_0" index="0" speed="8.00" length="10.13" shape="2450.96,1046.80 2449.40,1049.40 2446.65,1051.05 2442.80,1051.60"/>
    </edge>
    <edge id=":H3_9" function="internal">
        <lane id=":H3_9_0" index="0" speed="6.51" length="9.03" shape="2442.80,1048.40 2445.25,1048.05 2447.00,1047.00 2448.05,1045.25 2448.40,1042.80"/>
    </edge>
    <edge id=":H3_10" function="internal">
        <lane id=":H3_10_0" index="0" speed="13.89" length="14.40" shape="2442.80,1048.40 2457.20,1048.40"/>
    </edge>
    <edge id=":H3_11" function="internal">
        <lane id=":H3_11_0" index="0" speed="8.00" length="4.07" shape="2442.80,1048.40 2446.65,1048.95 2446.80,1049.04"/>
    </edge>
    <edge id=":H3_15" function="internal">
        <lane id=":H3_15_0" index="0" speed="8.00" length="10.13" shape="2446.80,1049.04 2449.40,1050.60 2451.05,1053.35 2451.60,1057.20"/>
    </edge>
    <edge id=":H4_0" function="internal">
        <lane id=":H4_0_0" index="0" speed="6.51" length="9.03" shape="2448.40,1407.20 2448.05,1404.75 2447.00,1403.00 2445.25,1401.95 2442.80,1401.60"/>
    </edge>
    <edge id=":H4_1" function="internal">
        <lane id=":H4_1_0" index="0" speed="13.89" length="14.40" shape="2448.40,1407.20 2448.40,1392.80"/>
    </edge>
    <edge id=":H4_2" function="internal">
        <lane id=":H4_2_0" index="0" speed="8.00" length="4.07" shape="2448.40,1407.20 2448.95,1403.35 2449.04,1403.20"/>
    </edge>
    <edge id=":H4_12" function="internal">
        <lane id=":H4_12_0" index="0" speed="8.00" length="10.13" shape="2449.04,1403.20 2450.60,1400.60 2453.35,1398.95 2457.20,1398.40"/>
    </edge>
    <edge id=":H4_3" function="internal">
        <lane id=":H4_3_0" index="0" speed="6.51" length="9.03" shape="2457.20,1401.60 2454.75,1401.95 2453.00,1403.00 2451.95,1404.75 2451.60,1407.20"/>
    </edge>
    <edge id=":H4_4" function="internal">
        <lane id=":H4_4_0" index="0" speed="13.89" length="14.40" shape="2457.20,1401.60 2442.80,1401.60"/>
    </edge>
    <edge id=":H4_5" function="internal">
        <lane id=":H4_5_0" index="0" speed="8.00" length="4.07" shape="2457.20,1401.60 2453.35,1401.05 2453.20,1400.96"/>
    </edge>
    <edge id=":H4_13" function="internal">
        <lane id=":H4_13_0" index="0" speed="8.00" length="10.13" shape="2453.20,1400.96 2450.60,1399.40 2448.95,1396.65 2448.40,1392.80"/>
    </edge>
    <edge id=":H4_6" function="internal">
        <lane id=":H4_6_0" index="0" speed="6.51" length="9.03" shape="2451.60,1392.80 2451.95,1395.25 2453.00,1397.00 2454.75,1398.05 2457.20,1398.40"/>
    </edge>
    <edge id=":H4_7" function="internal">
        <lane id=":H4_7_0" index="0" speed="13.89" length="14.40" shape="2451.60,1392.80 2451.60,1407.20"/>
    </edge>
    <edge id=":H4_8" function="internal">
        <lane id=":H4_8_0" index="0" speed="8.00" length="4.07" shape="2451.60,1392.80 2451.05,1396.65 2450.96,1396.80"/>
    </edge>
    <edge id=":H4_14" function="internal">
        <lane id=":H4_14_0" index="0" speed="8.00" length="10.13" shape="2450.96,1396.80 2449.40,1399.40 2446.65,1401.05 2442.80,1401.60"/>
    </edge>
    <edge id=":H4_9" function="internal">
        <lane id=":H4_9_0" index="0" speed="6.51" length="9.03" shape="2442.80,1398.40 2445.25,1398.05 2447.00,1397.00 2448.05,1395.25 2448.40,1392.80"/>
    </edge>
    <edge id=":H4_10" function="internal">
        <lane id=":H4_10_0" index="0" speed="13.89" length="14.40" shape="2442.80,1398.40 2457.20,1398.40"/>
    </edge>
    <edge id=":H4_11" function="internal">
        <lane id=":H4_11_0" index="0" speed="8.00" length="4.07" shape="2442.80,1398.40 2446.65,1398.95 2446.80,1399.04"/>
    </edge>
    <edge id=":H4_15" function="internal">
        <lane id=":H4_15_0" index="0" speed="8.00" length="10.13" shape="2446.80,1399.04 2449.40,1400.60 2451.05,1403.35 2451.60,1407.20"/>
    </edge>
    <edge id=":H5_0" function="internal">
        <lane id=":H5_0_0" index="0" speed="6.51" length="9.03" shape="2448.40,1757.20 2448.05,1754.75 2447.00,1753.00 2445.25,1751.95 2442.80,1751.60"/>
    </edge>
    <edge id=":H5_1" function="internal">
        <lane id=":H5_1_0" index="0" speed="13.89" length="14.40" shape="2448.40,1757.20 2448.40,1742.80"/>
    </edge>
    <edge id=":H5_2" function="internal">
        <lane id=":H5_2_0" index="0" speed="8.00" length="4.07" shape="2448.40,1757.20 2448.95,1753.35 2449.04,1753.20"/>
    </edge>
    <edge id=":H5_12" function="internal">
        <lane id=":H5_12_0" index="0" speed="8.00" length="10.13" shape="2449.04,1753.20 2450.60,1750.60 2453.35,1748.95 2457.20,1748.40"/>
    </edge>
    <edge id=":H5_3" function="internal">
        <lane id=":H5_3_0" index="0" speed="6.51" length="9.03" shape="2457.20,1751.60 2454.75,1751.95 2453.00,1753.00 2451.95,1754.75 2451.60,1757.20"/>
    </edge>
    <edge id=":H5_4" function="internal">
        <lane id=":H5_4_0" index="0" speed="13.89" length="14.40" shape="2457.20,1751.60 2442.80,1751.60"/>
    </edge>
    <edge id=":H5_5" function="internal">
        <lane id=":H5_5_0" index="0" speed="8.00" length="4.07" shape="2457.20,1751.60 2453.35,1751.05 2453.20,1750.96"/>
    </edge>
    <edge id=":H5_13" function="internal">
        <lane id=":H5_13_0" index="0" speed="8.00" length="10.13" shape="2453.20,1750.96 2450.60,1749.40 2448.95,1746.65 2448.40,1742.80"/>
    </edge>
    <edge id=":H5_6" function="internal">
        <lane id=":H5_6_0" index="0" speed="6.51" length="9.03" shape="2451.60,1742.80 2451.95,1745.25 2453.00,1747.00 2454.75,1748.05 2457.20,1748.40"/>
    </edge>
    <edge id=":H5_7" function="internal">
        <lane id=":H5_7_0" index="0" speed="13.89" length="14.40" shape="2451.60,1742.80 2451.60,1757.20"/>
    </edge>
    <edge id=":H5_8" function="internal">
        <lane id=":H5_8_0" index="0" speed="8.00" length="4.07" shape="2451.60,1742.80 2451.05,1746.65 2450.96,1746.80"/>
    </edge>
    <edge id=":H5_14" function="internal">
        <lane id=":H5_14_0" index="0" speed="8.00" length="10.13" shape="2450.96,1746.80 2449.40,1749.40 2446.65,1751.05 2442.80,1751.60"/>
    </edge>
    <edge id=":H5_9" function="internal">
        <lane id=":H5_9_0" index="0" speed="6.51" length="9.03" shape="2442.80,1748.40 2445.25,1748.05 2447.00,1747.00 2448.05,1745.25 2448.40,1742.80"/>
    </edge>
    <edge id=":H5_10" function="internal">
        <lane id=":H5_10_0" index="0" speed="13.89" length="14.40" shape="2442.80,1748.40 2457.20,1748.40"/>
    </edge>
    <edge id=":H5_11" function="internal">
        <lane id=":H5_11_0" index="0" speed="8.00" length="4.07" shape="2442.80,1748.40 2446.65,1748.95 2446.80,1749.04"/>
    </edge>
    <edge id=":H5_15" function="internal">
        <lane id=":H5_15_0" index="0" speed="8.00" length="10.13" shape="2446.80,1749.04 2449.40,1750.60 2451.05,1753.35 2451.60,1757.20"/>
    </edge>
    <edge id=":H6_0" function="internal">
        <lane id=":H6_0_0" index="0" speed="6.51" length="9.03" shape="2448.40,2107.20 2448.05,2104.75 2447.00,2103.00 2445.25,2101.95 2442.80,2101.60"/>
    </edge>
    <edge id=":H6_1" function="internal">
        <lane id=":H6_1_0" index="0" speed="13.89" length="14.40" shape="2448.40,2107.20 2448.40,2092.80"/>
    </edge>
    <edge id=":H6_2" function="internal">
        <lane id=":H6_2_0" index="0" speed="8.00" length="4.07" shape="2448.40,2107.20 2448.95,2103.35 2449.04,2103.20"/>
    </edge>
    <edge id=":H6_12" function="internal">
        <lane id=":H6_12_0" index="0" speed="8.00" length="10.13" shape="2449.04,2103.20 2450.60,2100.60 2453.35,2098.95 2457.20,2098.40"/>
    </edge>
    <edge id=":H6_3" function="internal">
        <lane id=":H6_3_0" index="0" speed="6.51" length="9.03" shape="2457.20,2101.60 2454.75,2101.95 2453.00,2103.00 2451.95,2104.75 2451.60,2107.20"/>
    </edge>
    <edge id=":H6_4" function="internal">
        <lane id=":H6_4_0" index="0" speed="13.89" length="14.40" shape="2457.20,2101.60 2442.80,2101.60"/>
    </edge>
    <edge id=":H6_5" function="internal">
        <lane id=":H6_5_0" index="0" speed="8.00" length="4.07" shape="2457.20,2101.60 2453.35,2101.05 2453.20,2100.96"/>
    </edge>
    <edge id=":H6_13" function="internal">
        <lane id=":H6_13_0" index="0" speed="8.00" length="10.13" shape="2453.20,2100.96 2450.60,2099.40 2448.95,2096.65 2448.40,2092.80"/>
    </edge>
    <edge id=":H6_6" function="internal">
        <lane id=":H6_6_0" index="0" speed="6.51" length="9.03" shape="2451.60,2092.80 2451.95,2095.25 2453.00,2097.00 2454.75,2098.05 2457.20,2098.40"/>
    </edge>
    <edge id=":H6_7" function="internal">
        <lane id=":H6_7_0" index="0" speed="13.89" length="14.40" shape="2451.60,2092.80 2451.60,2107.20"/>
    </edge>
    <edge id=":H6_8" function="internal">
        <lane id=":H6_8_0" index="0" speed="8.00" length="4.07" shape="2451.60,2092.80 2451.05,2096.65 2450.96,2096.80"/>
    </edge>
    <edge id=":H6_14" function="internal">
        <lane id=":H6_14_0" index="0" speed="8.00" length="10.13" shape="2450.96,2096.80 2449.40,2099.40 2446.65,2101.05 2442.80,2101.60"/>
    </edge>
    <edge id=":H6_9" function="internal">
        <lane id=":H6_9_0" index="0" speed="6.51" length="9.03" shape="2442.80,2098.40 2445.25,2098.05 2447.00,2097.00 2448.05,2095.25 2448.40,2092.80"/>
    </edge>
    <edge id=":H6_10" function="internal">
        <lane id=":H6_10_0" index="0" speed="13.89" length="14.40" shape="2442.80,2098.40 2457.20,2098.40"/>
    </edge>
    <edge id=":H6_11" function="internal">
        <lane id=":H6_11_0" index="0" speed="8.00" length="4.07" shape="2442.80,2098.40 2446.65,2098.95 2446.80,2099.04"/>
    </edge>
    <edge id=":H6_15" function="internal">
        <lane id=":H6_15_0" index="0" speed="8.00" length="10.13" shape="2446.80,2099.04 2449.40,2100.60 2451.05,2103.35 2451.60,2107.20"/>
    </edge>
    <edge id=":H7_0" function="internal">
        <lane id=":H7_0_0" index="0" speed="6.51" length="9.03" shape="2448.40,2457.20 2448.05,2454.75 2447.00,2453.00 2445.25,2451.95 2442.80,2451.60"/>
    </edge>
    <edge id=":H7_1" function="internal">
        <lane id=":H7_1_0" index="0" speed="13.89" length="14.40" shape="2448.40,2457.20 2448.40,2442.80"/>
    </edge>
    <edge id=":H7_2" function="internal">
        <lane id=":H7_2_0" index="0" speed="8.00" length="4.07" shape="2448.40,2457.20 2448.95,2453.35 2449.04,2453.20"/>
    </edge>
    <edge id=":H7_12" function="internal">
        <lane id=":H7_12_0" index="0" speed="8.00" length="10.13" shape="2449.04,2453.20 2450.60,2450.60 2453.35,2448.95 2457.20,2448.40"/>
    </edge>
    <edge id=":H7_3" function="internal">
        <lane id=":H7_3_0" index="0" speed="6.51" length="9.03" shape="2457.20,2451.60 2454.75,2451.95 2453.00,2453.00 2451.95,2454.75 2451.60,2457.20"/>
    </edge>
    <edge id=":H7_4" function="internal">
        <lane id=":H7_4_0" index="0" speed="13.89" length="14.40" shape="2457.20,2451.60 2442.80,2451.60"/>
    </edge>
    <edge id=":H7_5" function="internal">
        <lane id=":H7_5_0" index="0" speed="8.00" length="4.07" shape="2457.20,2451.60 2453.35,2451.05 2453.20,2450.96"/>
    </edge>
    <edge id=":H7_13" function="internal">
        <lane id=":H7_13_0" index="0" speed="8.00" length="10.13" shape="2453.20,2450.96 2450.60,2449.40 2448.95,2446.65 2448.40,2442.80"/>
    </edge>
    <edge id=":H7_6" function="internal">
        <lane id=":H7_6_0" index="0" speed="6.51" length="9.03" shape="2451.60,2442.80 2451.95,2445.25 2453.00,2447.00 2454.75,2448.05 2457.20,2448.40"/>
    </edge>
    <edge id=":H7_7" function="internal">
        <lane id=":H7_7_0" index="0" speed="13.89" length="14.40" shape="2451.60,2442.80 2451.60,2457.20"/>
    </edge>
    <edge id=":H7_8" function="internal">
        <lane id=":H7_8_0" index="0" speed="8.00" length="4.07" shape="2451.60,2442.80 2451.05,2446.65 2450.96,2446.80"/>
    </edge>
    <edge id=":H7_14" function="internal">
        <lane id=":H7_14_0" index="0" speed="8.00" length="10.13" shape="2450.96,2446.80 2449.40,2449.40 2446.65,2451.05 2442.80,2451.60"/>
    </edge>
    <edge id=":H7_9" function="internal">
        <lane id=":H7_9_0" index="0" speed="6.51" length="9.03" shape="2442.80,2448.40 2445.25,2448.05 2447.00,2447.00 2448.05,2445.25 2448.40,2442.80"/>
    </edge>
    <edge id=":H7_10" function="internal">
        <lane id=":H7_10_0" index="0" speed="13.89" length="14.40" shape="2442.80,2448.40 2457.20,2448.40"/>
    </edge>
    <edge id=":H7_11" function="internal">
        <lane id=":H7_11_0" index="0" speed="8.00" length="4.07" shape="2442.80,2448.40 2446.65,2448.95 2446.80,2449.04"/>
    </edge>
    <edge id=":H7_15" function="internal">
        <lane id=":H7_15_0" index="0" speed="8.00" length="10.13" shape="2446.80,2449.04 2449.40,2450.60 2451.05,2453.35 2451.60,2457.20"/>
    </edge>
    <edge id=":H8_0" function="internal">
        <lane id=":H8_0_0" index="0" speed="6.51" length="9.03" shape="2448.40,2807.20 2448.05,2804.75 2447.00,2803.00 2445.25,2801.95 2442.80,2801.60"/>
    </edge>
    <edge id=":H8_1" function="internal">
        <lane id=":H8_1_0" index="0" speed="13.89" length="14.40" shape="2448.40,2807.20 2448.40,2792.80"/>
    </edge>
    <edge id=":H8_2" function="internal">
        <lane id=":H8_2_0" index="0" speed="8.00" length="4.07" shape="2448.40,2807.20 2448.95,2803.35 2449.04,2803.20"/>
    </edge>
    <edge id=":H8_12" function="internal">
        <lane id=":H8_12_0" index="0" speed="8.00" length="10.13" shape="2449.04,2803.20 2450.60,2800.60 2453.35,2798.95 2457.20,2798.40"/>
    </edge>
    <edge id=":H8_3" function="internal">
        <lane id=":H8_3_0" index="0" speed="6.51" length="9.03" shape="2457.20,2801.60 2454.75,2801.95 2453.00,2803.00 2451.95,2804.75 2451.60,2807.20"/>
    </edge>
    <edge id=":H8_4" function="internal">
        <lane id=":H8_4_0" index="0" speed="13.89" length="14.40" shape="2457.20,2801.60 2442.80,2801.60"/>
    </edge>
    <edge id=":H8_5" function="internal">
        <lane id=":H8_5_0" index="0" speed="8.00" length="4.07" shape="2457.20,2801.60 2453.35,2801.05 2453.20,2800.96"/>
    </edge>
    <edge id=":H8_13" function="internal">
        <lane id=":H8_13_0" index="0" speed="8.00" length="10.13" shape="2453.20,2800.96 2450.60,2799.40 2448.95,2796.65 2448.40,2792.80"/>
    </edge>
    <edge id=":H8_6" function="internal">
        <lane id=":H8_6_0" index="0" speed="6.51" length="9.03" shape="2451.60,2792.80 2451.95,2795.25 2453.00,2797.00 2454.75,2798.05 2457.20,2798.40"/>
    </edge>
    <edge id=":H8_7" function="internal">
        <lane id=":H8_7_0" index="0" speed="13.89" length="14.40" shape="2451.60,2792.80 2451.60,2807.20"/>
    </edge>
    <edge id=":H8_8" function="internal">
        <lane id=":H8_8_0" index="0" speed="8.00" length="4.07" shape="2451.60,2792.80 2451.05,2796.65 2450.96,2796.80"/>
    </edge>
    <edge id=":H8_14" function="internal">
        <lane id=":H8_14_0" index="0" speed="8.00" length="10.13" shape="2450.96,2796.80 2449.40,2799.40 2446.65,2801.05 2442.80,2801.60"/>
    </edge>
    <edge id=":H8_9" function="internal">
        <lane id=":H8_9_0" index="0" speed="6.51" length="9.03" shape="2442.80,2798.40 2445.25,2798.05 2447.00,2797.00 2448.05,2795.25 2448.40,2792.80"/>
    </edge>
    <edge id=":H8_10" function="internal">
        <lane id=":H8_10_0" index="0" speed="13.89" length="14.40" shape="2442.80,2798.40 2457.20,2798.40"/>
    </edge>
    <edge id=":H8_11" function="internal">
        <lane id=":H8_11_0" index="0" speed="8.00" length="4.07" shape="2442.80,2798.40 2446.65,2798.95 2446.80,2799.04"/>
    </edge>
    <edge id=":H8_15" function="internal">
        <lane id=":H8_15_0" index="0" speed="8.00" length="10.13" shape="2446.80,2799.04 2449.40,2800.60 2451.05,2803.35 2451.60,2807.20"/>
    </edge>
    <edge id=":H9_0" function="internal">
        <lane id=":H9_0_0" index="0" speed="13.89" length="14.40" shape="2457.20,3151.60 2442.80,3151.60"/>
    </edge>
    <edge id=":H9_1" function="internal">
        <lane id=":H9_1_0" index="0" speed="8.00" length="4.07" shape="2457.20,3151.60 2453.35,3151.05 2453.20,3150.96"/>
    </edge>
    <edge id=":H9_6" function="internal">
        <lane id=":H9_6_0" index="0" speed="8.00" length="10.13" shape="2453.20,3150.96 2450.60,3149.40 2448.95,3146.65 2448.40,3142.80"/>
    </edge>
    <edge id=":H9_2" function="internal">
        <lane id=":H9_2_0" index="0" speed="6.51" length="9.03" shape="2451.60,3142.80 2451.95,3145.25 2453.00,3147.00 2454.75,3148.05 2457.20,3148.40"/>
    </edge>
    <edge id=":H9_3" function="internal">
        <lane id=":H9_3_0" index="0" speed="8.00" length="14.19" shape="2451.60,3142.80 2451.05,3146.65 2449.40,3149.40 2446.65,3151.05 2442.80,3151.60"/>
    </edge>
    <edge id=":H9_4" function="internal">
        <lane id=":H9_4_0" index="0" speed="6.51" length="9.03" shape="2442.80,3148.40 2445.25,3148.05 2447.00,3147.00 2448.05,3145.25 2448.40,3142.80"/>
    </edge>
    <edge id=":H9_5" function="internal">
        <lane id=":H9_5_0" index="0" speed="13.89" length="14.40" shape="2442.80,3148.40 2457.20,3148.40"/>
    </edge>
    <edge id=":I0_0" function="internal">
        <lane id=":I0_0_0" index="0" speed="6.51" length="9.03" shape="2798.40,7.20 2798.05,4.75 2797.00,3.00 2795.25,1.95 2792.80,1.60"/>
    </edge>
    <edge id=":I0_1" function="internal">
        <lane id=":I0_1_0" index="0" speed="8.00" length="14.19" shape="2798.40,7.20 2798.95,3.35 2800.60,0.60 2803.35,-1.05 2807.20,-1.60"/>
    </edge>
    <edge id=":I0_2" function="internal">
        <lane id=":I0_2_0" index="0" speed="6.51" length="9.03" shape="2807.20,1.60 2804.75,1.95 2803.00,3.00 2801.95,4.75 2801.60,7.20"/>
    </edge>
    <edge id=":I0_3" function="internal">
        <lane id=":I0_3_0" index="0" speed="13.89" length="14.40" shape="2807.20,1.60 2792.80,1.60"/>
    </edge>
    <edge id=":I0_4" function="internal">
        <lane id=":I0_4_0" index="0" speed="13.89" length="14.40" shape="2792.80,-1.60 2807.20,-1.60"/>
    </edge>
    <edge id=":I0_5" function="internal">
        <lane id=":I0_5_0" index="0" speed="8.00" length="4.07" shape="2792.80,-1.60 2796.65,-1.05 2796.80,-0.96"/>
    </edge>
    <edge id=":I0_6" function="internal">
        <lane id=":I0_6_0" index="0" speed="8.00" length="10.13" shape="2796.80,-0.96 2799.40,0.60 2801.05,3.35 2801.60,7.20"/>
    </edge>
    <edge id=":I1_0" function="internal">
        <lane id=":I1_0_0" index="0" speed="6.51" length="9.03" shape="2798.40,357.20 2798.05,354.75 2797.00,353.00 2795.25,351.95 2792.80,351.60"/>
    </edge>
    <edge id=":I1_1" function="internal">
        <lane id=":I1_1_0" index="0" speed="13.89" length="14.40" shape="2798.40,357.20 2798.40,342.80"/>
    </edge>
    <edge id=":I1_2" function="internal">
        <lane id=":I1_2_0" index="0" speed="8.00" length="4.07" shape="2798.40,357.20 2798.95,353.35 2799.04,353.20"/>
    </edge>
    <edge id=":I1_12" function="internal">
        <lane id=":I1_12_0" index="0" speed="8.00" length="10.13" shape="2799.04,353.20 2800.60,350.60 2803.35,348.95 2807.20,348.40"/>
    </edge>
    <edge id=":I1_3" function="internal">
        <lane id=":I1_3_0" index="0" speed="6.51" length="9.03" shape="2807.20,351.60 2804.75,351.95 2803.00,353.00 2801.95,354.75 2801.60,357.20"/>
    </edge>
    <edge id=":I1_4" function="internal">
        <lane id=":I1_4_0" index="0" speed="13.89" length="14.40" shape="2807.20,351.60 2792.80,351.60"/>
    </edge>
    <edge id=":I1_5" function="internal">
        <lane id=":I1_5_0" index="0" speed="8.00" length="4.07" shape="2807.20,351.60 2803.35,351.05 2803.20,350.96"/>
    </edge>
    <edge id=":I1_13" function="internal">
        <lane id=":I1_13_0" index="0" speed="8.00" length="10.13" shape="2803.20,350.96 2800.60,349.40 2798.95,346.65 2798.40,342.80"/>
    </edge>
    <edge id=":I1_6" function="internal">
        <lane id=":I1_6_0" index="0" speed="6.51" length="9.03" shape="2801.60,342.80 2801.95,345.25 2803.00,347.00 2804.75,348.05 2807.20,348.40"/>
    </edge>
    <edge id=":I1_7" function="internal">
        <lane id=":I1_7_0" index="0" speed="13.89" length="14.40" shape="2801.60,342.80 2801.60,357.20"/>
    </edge>
    <edge id=":I1_8" function="internal">
        <lane id=":I1_8_0" index="0" speed="8.00" length="4.07" shape="2801.60,342.80 2801.05,346.65 2800.96,346.80"/>
    </edge>
    <edge id=":I1_14" function="internal">
        <lane id=":I1_14_0" index="0" speed="8.00" length="10.13" shape="2800.96,346.80 2799.40,349.40 2796.65,351.05 2792.80,351.60"/>
    </edge>
    <edge id=":I1_9" function="internal">
        <lane id=":I1_9_0" index="0" speed="6.51" length="9.03" shape="2792.80,348.40 2795.25,348.05 2797.00,347.00 2798.05,345.25 2798.40,342.80"/>
    </edge>
    <edge id=":I1_10" function="internal">
        <lane id=":I1_10_0" index="0" speed="13.89" length="14.40" shape="2792.80,348.40 2807.20,348.40"/>
    </edge>
    <edge id=":I1_11" function="internal">
        <lane id=":I1_11_0" index="0" speed="8.00" length="4.07" shape="2792.80,348.40 2796.65,348.95 2796.80,349.04"/>
    </edge>
    <edge id=":I1_15" function="internal">
        <lane id=":I1_15_0" index="0" speed="8.00" length="10.13" shape="2796.80,349.04 2799.40,350.60 2801.05,353.35 2801.60,357.20"/>
    </edge>
    <edge id=":I2_0" function="internal">
        <lane id=":I2_0_0" index="0" speed="6.51" length="9.03" shape="2798.40,707.20 2798.05,704.75 2797.00,703.00 2795.25,701.95 2792.80,701.60"/>
    </edge>
    <edge id=":I2_1" function="internal">
        <lane id=":I2_1_0" index="0" speed="13.89" length="14.40" shape="2798.40,707.20 2798.40,692.80"/>
    </edge>
    <edge id=":I2_2" function="internal">
        <lane id=":I2_2_0" index="0" speed="8.00" length="4.07" shape="2798.40,707.20 2798.95,703.35 2799.04,703.20"/>
    </edge>
    <edge id=":I2_12" function="internal">
        <lane id=":I2_12_0" index="0" speed="8.00" length="10.13" shape="2799.04,703.20 2800.60,700.60 2803.35,698.95 2807.20,698.40"/>
    </edge>
    <edge id=":I2_3" function="internal">
        <lane id=":I2_3_0" index="0" speed="6.51" length="9.03" shape="2807.20,701.60 2804.75,701.95 2803.00,703.00 2801.95,704.75 2801.60,707.20"/>
    </edge>
    <edge id=":I2_4" function="internal">
        <lane id=":I2_4_0" index="0" speed="13.89" length="14.40" shape="2807.20,701.60 2792.80,701.60"/>
    </edge>
    <edge id=":I2_5" function="internal">
        <lane id=":I2_5_0" index="0" speed="8.00" length="4.07" shape="2807.20,701.60 2803.35,701.05 2803.20,700.96"/>
    </edge>
    <edge id=":I2_13" function="internal">
        <lane id=":I2_13_0" index="0" speed="8.00" length="10.13" shape="2803.20,700.96 2800.60,699.40 2798.95,696.65 2798.40,692.80"/>
    </edge>
    <edge id=":I2_6" function="internal">
        <lane id=":I2_6_0" index="0" speed="6.51" length="9.03" shape="2801.60,692.80 2801.95,695.25 2803.00,697.00 2804.75,698.05 2807.20,698.40"/>
    </edge>
    <edge id=":I2_7" function="internal">
        <lane id=":I2_7_0" index="0" speed="13.89" length="14.40" shape="2801.60,692.80 2801.60,707.20"/>
    </edge>
    <edge id=":I2_8" function="internal">
        <lane id=":I2_8_0" index="0" speed="8.00" length="4.07" shape="2801.60,692.80 2801.05,696.65 2800.96,696.80"/>
    </edge>
    <edge id=":I2_14" function="internal">
        <lane id=":I2_14_0" index="0" speed="8.00" length="10.13" shape="2800.96,696.80 2799.40,699.40 2796.65,701.05 2792.80,701.60"/>
    </edge>
    <edge id=":I2_9" function="internal">
        <lane id=":I2_9_0" index="0" speed="6.51" length="9.03" shape="2792.80,698.40 2795.25,698.05 2797.00,697.00 2798.05,695.25 2798.40,692.80"/>
    </edge>
    <edge id=":I2_10" function="internal">
        <lane id=":I2_10_0" index="0" speed="13.89" length="14.40" shape="2792.80,698.40 2807.20,698.40"/>
    </edge>
    <edge id=":I2_11" function="internal">
        <lane id=":I2_11_0" index="0" speed="8.00" length="4.07" shape="2792.80,698.40 2796.65,698.95 2796.80,699.04"/>
    </edge>
    <edge id=":I2_15" function="internal">
        <lane id=":I2_15_0" index="0" speed="8.00" length="10.13" shape="2796.80,699.04 2799.40,700.60 2801.05,703.35 2801.60,707.20"/>
    </edge>
    <edge id=":I3_0" function="internal">
        <lane id=":I3_0_0" index="0" speed="6.51" length="9.03" shape="2798.40,1057.20 2798.05,1054.75 2797.00,1053.00 2795.25,1051.95 2792.80,1051.60"/>
    </edge>
    <edge id=":I3_1" function="internal">
        <lane id=":I3_1_0" index="0" speed="13.89" length="14.40" shape="2798.40,1057.20 2798.40,1042.80"/>
    </edge>
    <edge id=":I3_2" function="internal">
        <lane id=":I3_2_0" index="0" speed="8.00" length="4.07" shape="2798.40,1057.20 2798.95,1053.35 2799.04,1053.20"/>
    </edge>
    <edge id=":I3_12" function="internal">
        <lane id=":I3_12_0" index="0" speed="8.00" length="10.13" shape="2799.04,1053.20 2800.60,1050.60 2803.35,1048.95 2807.20,1048.40"/>
    </edge>
    <edge id=":I3_3" function="internal">
        <lane id=":I3_3_0" index="0" speed="6.51" length="9.03" shape="2807.20,1051.60 2804.75,1051.95 2803.00,1053.00 2801.95,1054.75 2801.60,1057.20"/>
    </edge>
    <edge id=":I3_4" function="internal">
        <lane id=":I3_4_0" index="0" speed="13.89" length="14.40" shape="2807.20,1051.60 2792.80,1051.60"/>
    </edge>
    <edge id=":I3_5" function="internal">
        <lane id=":I3_5_0" index="0" speed="8.00" length="4.07" shape="2807.20,1051.60 2803.35,1051.05 2803.20,1050.96"/>
    </edge>
    <edge id=":I3_13" function="internal">
        <lane id=":I3_13_0" index="0" speed="8.00" length="10.13" shape="2803.20,1050.96 2800.60,1049.40 2798.95,1046.65 2798.40,1042.80"/>
    </edge>
    <edge id=":I3_6" function="internal">
        <lane id=":I3_6_0" index="0" speed="6.51" length="9.03" shape="2801.60,1042.80 2801.95,1045.25 2803.00,1047.00 2804.75,1048.05 2807.20,1048.40"/>
    </edge>
    <edge id=":I3_7" function="internal">
        <lane id=":I3_7_0" index="0" speed="13.89" length="14.40" shape="2801.60,1042.80 2801.60,1057.20"/>
    </edge>
    <edge id=":I3_8" function="internal">
        <lane id=":I3_8_0" index="0" speed="8.00" length="4.07" shape="2801.60,1042.80 2801.05,1046.65 2800.96,1046.80"/>
    </edge>
    <edge id=":I3_14" function="internal">
        <lane id=":I3_14_0" index="0" speed="8.00" length="10.13" shape="2800.96,1046.80 2799.40,1049.40 2796.65,1051.05 2792.80,1051.60"/>
    </edge>
    <edge id=":I3_9" function="internal">
        <lane id=":I3_9_0" index="0" speed="6.51" length="9.03" shape="2792.80,1048.40 2795.25,1048.05 2797.00,1047.00 2798.05,1045.25 2798.40,1042.80"/>
    </edge>
    <edge id=":I3_10" function="internal">
        <lane id=":I3_10_0" index="0" speed="13.89" length="14.40" shape="2792.80,1048.40 2807.20,1048.40"/>
    </edge>
    <edge id=":I3_11" function="internal">
        <lane id=":I3_11_0" index="0" speed="8.00" length="4.07" shape="2792.80,1048.40 2796.65,1048.95 2796.80,1049.04"/>
    </edge>
    <edge id=":I3_15" function="internal">
        <lane id=":I3_15_0" index="0" speed="8.00" length="10.13" shape="2796.80,1049.04 2799.40,1050.60 2801.05,1053.35 2801.60,1057.20"/>
    </edge>
    <edge id=":I4_0" function="internal">
        <lane id=":I4_0_0" index="0" speed="6.51" length="9.03" shape="2798.40,1407.20 2798.05,1404.75 2797.00,1403.00 2795.25,1401.95 2792.80,1401.60"/>
    </edge>
    <edge id=":I4_1" function="internal">
        <lane id=":I4_1_0" index="0" speed="13.89" length="14.40" shape="2798.40,1407.20 2798.40,1392.80"/>
    </edge>
    <edge id=":I4_2" function="internal">
        <lane id=":I4_2_0" index="0" speed="8.00" length="4.07" shape="2798.40,1407.20 2798.95,1403.35 2799.04,1403.20"/>
    </edge>
    <edge id=":I4_12" function="internal">
        <lane id=":I4_12_0" index="0" speed="8.00" length="10.13" shape="2799.04,1403.20 2800.60,1400.60 2803.35,1398.95 2807.20,1398.40"/>
    </edge>
    <edge id=":I4_3" function="internal">
        <lane id=":I4_3_0" index="0" speed="6.51" length="9.03" shape="2807.20,1401.60 2804.75,1401.95 2803.00,1403.00 2801.95,1404.75 2801.60,1407.20"/>
    </edge>
    <edge id=":I4_4" function="internal">
        <lane id=":I4_4_0" index="0" speed="13.89" length="14.40" shape="2807.20,1401.60 2792.80,1401.60"/>
    </edge>
    <edge id=":I4_5" function="internal">
        <lane id=":I4_5_0" index="0" speed="8.00" length="4.07" shape="2807.20,1401.60 2803.35,1401.05 2803.20,1400.96"/>
    </edge>
    <edge id=":I4_13" function="internal">
        <lane id=":I4_13_0" index="0" speed="8.00" length="10.13" shape="2803.20,1400.96 2800.60,1399.40 2798.95,1396.65 2798.40,1392.80"/>
    </edge>
    <edge id=":I4_6" function="internal">
        <lane id=":I4_6_0" index="0" speed="6.51" length="9.03" shape="2801.60,1392.80 2801.95,1395.25 2803.00,1397.00 2804.75,1398.05 2807.20,1398.40"/>
    </edge>
    <edge id=":I4_7" function="internal">
        <lane id=":I4_7_0" index="0" speed="13.89" length="14.40" shape="2801.60,1392.80 2801.60,1407.20"/>
    </edge>
    <edge id=":I4_8" function="internal">
        <lane id=":I4_8_0" index="0" speed="8.00" length="4.07" shape="2801.60,1392.80 2801.05,1396.65 2800.96,1396.80"/>
    </edge>
    <edge id=":I4_14" function="internal">
        <lane id=":I4_14_0" index="0" speed="8.00" length="10.13" shape="2800.96,1396.80 2799.40,1399.40 2796.65,1401.05 2792.80,1401.60"/>
    </edge>
    <edge id=":I4_9" function="internal">
        <lane id=":I4_9_0" index="0" speed="6.51" length="9.03" shape="2792.80,1398.40 2795.25,1398.05 2797.00,1397.00 2798.05,1395.25 2798.40,1392.80"/>
    </edge>
    <edge id=":I4_10" function="internal">
        <lane id=":I4_10_0" index="0" speed="13.89" length="14.40" shape="2792.80,1398.40 2807.20,1398.40"/>
    </edge>
    <edge id=":I4_11" function="internal">
        <lane id=":I4_11_0" index="0" speed="8.00" length="4.07" shape="2792.80,1398.40 2796.65,1398.95 2796.80,1399.04"/>
    </edge>
    <edge id=":I4_15" function="internal">
        <lane id=":I4_15_0" index="0" speed="8.00" length="10.13" shape="2796.80,1399.04 2799.40,1400.60 2801.05,1403.35 2801.60,1407.20"/>
    </edge>
    <edge id=":I5_0" function="internal">
        <lane id=":I5_0_0" index="0" speed="6.51" length="9.03" shape="2798.40,1757.20 2798.05,1754.75 2797.00,1753.00 2795.25,1751.95 2792.80,1751.60"/>
    </edge>
    <edge id=":I5_1" function="internal">
        <lane id=":I5_1_0" index="0" speed="13.89" length="14.40" shape="2798.40,1757.20 2798.40,1742.80"/>
    </edge>
    <edge id=":I5_2" function="internal">
        <lane id=":I5_2_0" index="0" speed="8.00" length="4.07" shape="2798.40,1757.20 2798.95,1753.35 2799.04,1753.20"/>
    </edge>
    <edge id=":I5_12" function="internal">
        <lane id=":I5_12_0" index="0" speed="8.00" length="10.13" shape="2799.04,1753.20 2800.60,1750.60 2803.35,1748.95 2807.20,1748.40"/>
    </edge>
    <edge id=":I5_3" function="internal">
        <lane id=":I5_3_0" index="0" speed="6.51" length="9.03" shape="2807.20,1751.60 2804.75,1751.95 2803.00,1753.00 2801.95,1754.75 2801.60,1757.20"/>
    </edge>
    <edge id=":I5_4" function="internal">
        <lane id=":I5_4_0" index="0" speed="13.89" length="14.40" shape="2807.20,1751.60 2792.80,1751.60"/>
    </edge>
    <edge id=":I5_5" function="internal">
        <lane id=":I5_5_0" index="0" speed="8.00" length="4.07" shape="2807.20,1751.60 2803.35,1751.05 2803.20,1750.96"/>
    </edge>
    <edge id=":I5_13" function="internal">
        <lane id=":I5_13_0" index="0" speed="8.00" length="10.13" shape="2803.20,1750.96 2800.60,1749.40 2798.95,1746.65 2798.40,1742.80"/>
    </edge>
    <edge id=":I5_6" function="internal">
        <lane id=":I5_6_0" index="0" speed="6.51" length="9.03" shape="2801.60,1742.80 2801.95,1745.25 2803.00,1747.00 2804.75,1748.05 2807.20,1748.40"/>
    </edge>
    <edge id=":I5_7" function="internal">
        <lane id=":I5_7_0" index="0" speed="13.89" length="14.40" shape="2801.60,1742.80 2801.60,1757.20"/>
    </edge>
    <edge id=":I5_8" function="internal">
        <lane id=":I5_8_0" index="0" speed="8.00" length="4.07" shape="2801.60,1742.80 2801.05,1746.65 2800.96,1746.80"/>
    </edge>
    <edge id=":I5_14" function="internal">
        <lane id=":I5_14_0" index="0" speed="8.00" length="10.13" shape="2800.96,1746.80 2799.40,1749.40 2796.65,1751.05 2792.80,1751.60"/>
    </edge>
    <edge id=":I5_9" function="internal">
        <lane id=":I5_9_0" index="0" speed="6.51" length="9.03" shape="2792.80,1748.40 2795.25,1748.05 2797.00,1747.00 2798.05,1745.25 2798.40,1742.80"/>
    </edge>
    <edge id=":I5_10" function="internal">
        <lane id=":I5_10_0" index="0" speed="13.89" length="14.40" shape="2792.80,1748.40 2807.20,1748.40"/>
    </edge>
    <edge id=":I5_11" function="internal">
        <lane id=":I5_11_0" index="0" speed="8.00" length="4.07" shape="2792.80,1748.40 2796.65,1748.95 2796.80,1749.04"/>
    </edge>
    <edge id=":I5_15" function="internal">
        <lane id=":I5_15_0" index="0" speed="8.00" length="10.13" shape="2796.80,1749.04 2799.40,1750.60 2801.05,1753.35 2801.60,1757.20"/>
    </edge>
    <edge id=":I6_0" function="internal">
        <lane id=":I6_0_0" index="0" speed="6.51" length="9.03" shape="2798.40,2107.20 2798.05,2104.75 2797.00,2103.00 2795.25,2101.95 2792.80,2101.60"/>
    </edge>
    <edge id=":I6_1" function="internal">
        <lane id=":I6_1_0" index="0" speed="13.89" length="14.40" shape="2798.40,2107.20 2798.40,2092.80"/>
    </edge>
    <edge id=":I6_2" function="internal">
        <lane id=":I6_2_0" index="0" speed="8.00" length="4.07" shape="2798.40,2107.20 2798.95,2103.35 2799.04,2103.20"/>
    </edge>
    <edge id=":I6_12" function="internal">
        <lane id=":I6_12_0" index="0" speed="8.00" length="10.13" shape="2799.04,2103.20 2800.60,2100.60 2803.35,2098.95 2807.20,2098.40"/>
    </edge>
    <edge id=":I6_3" function="internal">
        <lane id=":I6_3_0" index="0" speed="6.51" length="9.03" shape="2807.20,2101.60 2804.75,2101.95 2803.00,2103.00 2801.95,2104.75 2801.60,2107.20"/>
    </edge>
    <edge id=":I6_4" function="internal">
        <lane id=":I6_4_0" index="0" speed="13.89" length="14.40" shape="2807.20,2101.60 2792.80,2101.60"/>
    </edge>
    <edge id=":I6_5" function="internal">
        <lane id=":I6_5_0" index="0" speed="8.00" length="4.07" shape="2807.20,2101.60 2803.35,2101.05 2803.20,2100.96"/>
    </edge>
    <edge id=":I6_13" function="internal">
        <lane id=":I6_13_0" index="0" speed="8.00" length="10.13" shape="2803.20,2100.96 2800.60,2099.40 2798.95,2096.65 2798.40,2092.80"/>
    </edge>
    <edge id=":I6_6" function="internal">
        <lane id=":I6_6_0" index="0" speed="6.51" length="9.03" shape="2801.60,2092.80 2801.95,2095.25 2803.00,2097.00 2804.75,2098.05 2807.20,2098.40"/>
    </edge>
    <edge id=":I6_7" function="internal">
        <lane id=":I6_7_0" index="0" speed="13.89" length="14.40" shape="2801.60,2092.80 2801.60,2107.20"/>
    </edge>
    <edge id=":I6_8" function="internal">
        <lane id=":I6_8_0" index="0" speed="8.00" length="4.07" shape="2801.60,2092.80 2801.05,2096.65 2800.96,2096.80"/>
    </edge>
    <edge id=":I6_14" function="internal">
        <lane id=":I6_14_0" index="0" speed="8.00" length="10.13" shape="2800.96,2096.80 2799.40,2099.40 2796.65,2101.05 2792.80,2101.60"/>
    </edge>
    <edge id=":I6_9" function="internal">
        <lane id=":I6_9_0" index="0" speed="6.51" length="9.03" shape="2792.80,2098.40 2795.25,2098.05 2797.00,2097.00 2798.05,2095.25 2798.40,2092.80"/>
    </edge>
    <edge id=":I6_10" function="internal">
        <lane id=":I6_10_0" index="0" speed="13.89" length="14.40" shape="2792.80,2098.40 2807.20,2098.40"/>
    </edge>
    <edge id=":I6_11" function="internal">
        <lane id=":I6_11_0" index="0" speed="8.00" length="4.07" shape="2792.80,2098.40 2796.65,2098.95 2796.80,2099.04"/>
    </edge>
    <edge id=":I6_15" function="internal">
        <lane id=":I6_15_0" index="0" speed="8.00" length="10.13" shape="2796.80,2099.04 2799.40,2100.60 2801.05,2103.35 2801.60,2107.20"/>
    </edge>
    <edge id=":I7_0" function="internal">
        <lane id=":I7_0_0" index="0" speed="6.51" length="9.03" shape="2798.40,2457.20 2798.05,2454.75 2797.00,2453.00 2795.25,2451.95 2792.80,2451.60"/>
    </edge>
    <edge id=":I7_1" function="internal">
        <lane id=":I7_1_0" index="0" speed="13.89" length="14.40" shape="2798.40,2457.20 2798.40,2442.80"/>
    </edge>
    <edge id=":I7_2" function="internal">
        <lane id=":I7_2_0" index="0" speed="8.00" length="4.07" shape="2798.40,2457.20 2798.95,2453.35 2799.04,2453.20"/>
    </edge>
    <edge id=":I7_12" function="internal">
        <lane id=":I7_12_0" index="0" speed="8.00" length="10.13" shape="2799.04,2453.20 2800.60,2450.60 2803.35,2448.95 2807.20,2448.40"/>
    </edge>
    <edge id=":I7_3" function="internal">
        <lane id=":I7_3_0" index="0" speed="6.51" length="9.03" shape="2807.20,2451.60 2804.75,2451.95 2803.00,2453.00 2801.95,2454.75 2801.60,2457.20"/>
    </edge>
    <edge id=":I7_4" function="internal">
        <lane id=":I7_4_0" index="0" speed="13.89" length="14.40" shape="2807.20,2451.60 2792.80,2451.60"/>
    </edge>
    <edge id=":I7_5" function="internal">
        <lane id=":I7_5_0" index="0" speed="8.00" length="4.07" shape="2807.20,2451.60 2803.35,2451.05 2803.20,2450.96"/>
    </edge>
    <edge id=":I7_13" function="internal">
        <lane id=":I7_13_0" index="0" speed="8.00" length="10.13" shape="2803.20,2450.96 2800.60,2449.40 2798.95,2446.65 2798.40,2442.80"/>
    </edge>
    <edge id=":I7_6" function="internal">
        <lane id=":I7_6_0" index="0" speed="6.51" length="9.03" shape="2801.60,2442.80 2801.95,2445.25 2803.00,2447.00 2804.75,2448.05 2807.20,2448.40"/>
    </edge>
    <edge id=":I7_7" function="internal">
        <lane id=":I7_7_0" index="0" speed="13.89" length="14.40" shape="2801.60,2442.80 2801.60,2457.20"/>
    </edge>
    <edge id=":I7_8" function="internal">
        <lane id=":I7_8_0" index="0" speed="8.00" length="4.07" shape="2801.60,2442.80 2801.05,2446.65 2800.96,2446.80"/>
    </edge>
    <edge id=":I7_14" function="internal">
        <lane id=":I7_14_0" index="0" speed="8.00" length="10.13" shape="2800.96,2446.80 2799.40,2449.40 2796.65,2451.05 2792.80,2451.60"/>
    </edge>
    <edge id=":I7_9" function="internal">
        <lane id=":I7_9_0" index="0" speed="6.51" length="9.03" shape="2792.80,2448.40 2795.25,2448.05 2797.00,2447.00 2798.05,2445.25 2798.40,2442.80"/>
    </edge>
    <edge id=":I7_10" function="internal">
        <lane id=":I7_10_0" index="0" speed="13.89" length="14.40" shape="2792.80,2448.40 2807.20,2448.40"/>
    </edge>
    <edge id=":I7_11" function="internal">
        <lane id=":I7_11_0" index="0" speed="8.00" length="4.07" shape="2792.80,2448.40 2796.65,2448.95 2796.80,2449.04"/>
    </edge>
    <edge id=":I7_15" function="internal">
        <lane id=":I7_15_0" index="0" speed="8.00" length="10.13" shape="2796.80,2449.04 2799.40,2450.60 2801.05,2453.35 2801.60,2457.20"/>
    </edge>
    <edge id=":I8_0" function="internal">
        <lane id=":I8_0_0" index="0" speed="6.51" length="9.03" shape="2798.40,2807.20 2798.05,2804.75 2797.00,2803.00 2795.25,2801.95 2792.80,2801.60"/>
    </edge>
    <edge id=":I8_1" function="internal">
        <lane id=":I8_1_0" index="0" speed="13.89" length="14.40" shape="2798.40,2807.20 2798.40,2792.80"/>
    </edge>
    <edge id=":I8_2" function="internal">
        <lane id=":I8_2_0" index="0" speed="8.00" length="4.07" shape="2798.40,2807.20 2798.95,2803.35 2799.04,2803.20"/>
    </edge>
    <edge id=":I8_12" function="internal">
        <lane id=":I8_12_0" index="0" speed="8.00" length="10.13" shape="2799.04,2803.20 2800.60,2800.60 2803.35,2798.95 2807.20,2798.40"/>
    </edge>
    <edge id=":I8_3" function="internal">
        <lane id=":I8_3_0" index="0" speed="6.51" length="9.03" shape="2807.20,2801.60 2804.75,2801.95 2803.00,2803.00 2801.95,2804.75 2801.60,2807.20"/>
    </edge>
    <edge id=":I8_4" function="internal">
        <lane id=":I8_4_0" index="0" speed="13.89" length="14.40" shape="2807.20,2801.60 2792.80,2801.60"/>
    </edge>
    <edge id=":I8_5" function="internal">
        <lane id=":I8_5_0" index="0" speed="8.00" length="4.07" shape="2807.20,2801.60 2803.35,2801.05 2803.20,2800.96"/>
    </edge>
    <edge id=":I8_13" function="internal">
        <lane id=":I8_13_0" index="0" speed="8.00" length="10.13" shape="2803.20,2800.96 2800.60,2799.40 2798.95,2796.65 2798.40,2792.80"/>
    </edge>
    <edge id=":I8_6" function="internal">
        <lane id=":I8_6_0" index="0" speed="6.51" length="9.03" shape="2801.60,2792.80 2801.95,2795.25 2803.00,2797.00 2804.75,2798.05 2807.20,2798.40"/>
    </edge>
    <edge id=":I8_7" function="internal">
        <lane id=":I8_7_0" index="0" speed="13.89" length="14.40" shape="2801.60,2792.80 2801.60,2807.20"/>
    </edge>
    <edge id=":I8_8" function="internal">
        <lane id=":I8_8_0" index="0" speed="8.00" length="4.07" shape="2801.60,2792.80 2801.05,2796.65 2800.96,2796.80"/>
    </edge>
    <edge id=":I8_14" function="internal">
        <lane id=":I8_14_0" index="0" speed="8.00" length="10.13" shape="2800.96,2796.80 2799.40,2799.40 2796.65,2801.05 2792.80,2801.60"/>
    </edge>
    <edge id=":I8_9" function="internal">
        <lane id=":I8_9_0" index="0" speed="6.51" length="9.03" shape="2792.80,2798.40 2795.25,2798.05 2797.00,2797.00 2798.05,2795.25 2798.40,2792.80"/>
    </edge>
    <edge id=":I8_10" function="internal">
        <lane id=":I8_10_0" index="0" speed="13.89" length="14.40" shape="2792.80,2798.40 2807.20,2798.40"/>
    </edge>
    <edge id=":I8_11" function="internal">
        <lane id=":I8_11_0" index="0" speed="8.00" length="4.07" shape="2792.80,2798.40 2796.65,2798.95 2796.80,2799.04"/>
    </edge>
    <edge id=":I8_15" function="internal">
        <lane id=":I8_15_0" index="0" speed="8.00" length="10.13" shape="2796.80,2799.04 2799.40,2800.60 2801.05,2803.35 2801.60,2807.20"/>
    </edge>
    <edge id=":I9_0" function="internal">
        <lane id=":I9_0_0" index="0" speed="13.89" length="14.40" shape="2807.20,3151.60 2792.80,3151.60"/>
    </edge>
    <edge id=":I9_1" function="internal">
        <lane id=":I9_1_0" index="0" speed="8.00" length="4.07" shape="2807.20,3151.60 2803.35,3151.05 2803.20,3150.96"/>
    </edge>
    <edge id=":I9_6" function="internal">
        <lane id=":I9_6_0" index="0" speed="8.00" length="10.13" shape="2803.20,3150.96 2800.60,3149.40 2798.95,3146.65 2798.40,3142.80"/>
    </edge>
    <edge id=":I9_2" function="internal">
        <lane id=":I9_2_0" index="0" speed="6.51" length="9.03" shape="2801.60,3142.80 2801.95,3145.25 2803.00,3147.00 2804.75,3148.05 2807.20,3148.40"/>
    </edge>
    <edge id=":I9_3" function="internal">
        <lane id=":I9_3_0" index="0" speed="8.00" length="14.19" shape="2801.60,3142.80 2801.05,3146.65 2799.40,3149.40 2796.65,3151.05 2792.80,3151.60"/>
    </edge>
    <edge id=":I9_4" function="internal">
        <lane id=":I9_4_0" index="0" speed="6.51" length="9.03" shape="2792.80,3148.40 2795.25,3148.05 2797.00,3147.00 2798.05,3145.25 2798.40,3142.80"/>
    </edge>
    <edge id=":I9_5" function="internal">
        <lane id=":I9_5_0" index="0" speed="13.89" length="14.40" shape="2792.80,3148.40 2807.20,3148.40"/>
    </edge>
    <edge id=":J0_0" function="internal">
        <lane id=":J0_0_0" index="0" speed="3.90" length="2.58" shape="3148.40,3.20 3148.30,2.50 3148.00,2.00 3147.50,1.70 3146.80,1.60"/>
    </edge>
    <edge id=":J0_1" function="internal">
        <lane id=":J0_1_0" index="0" speed="6.08" length="7.74" shape="3146.80,-1.60 3148.90,-1.30 3150.40,-0.40 3151.30,1.10 3151.60,3.20"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.51" length="9.03" shape="3148.40,357.20 3148.05,354.75 3147.00,353.00 3145.25,351.95 3142.80,351.60"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="13.89" length="14.40" shape="3148.40,357.20 3148.40,342.80"/>
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" speed="13.89" length="14.40" shape="3151.60,342.80 3151.60,357.20"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="8.00" length="4.07" shape="3151.60,342.80 3151.05,346.65 3150.96,346.80"/>
    </edge>
    <edge id=":J1_6" function="internal">
        <lane id=":J1_6_0" index="0" speed="8.00" length="10.13" shape="3150.96,346.80 3149.40,349.40 3146.65,351.05 3142.80,351.60"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="6.51" length="9.03" shape="3142.80,348.40 3145.25,348.05 3147.00,347.00 3148.05,345.25 3148.40,342.80"/>
    </edge>
    <edge id=":J1_5" function="internal">
        <lane id=":J1_5_0" index="0" speed="8.00" length="14.19" shape="3142.80,348.40 3146.65,348.95 3149.40,350.60 3151.05,353.35 3151.60,357.20"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.51" length="9.03" shape="3148.40,707.20 3148.05,704.75 3147.00,703.00 3145.25,701.95 3142.80,701.60"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="13.89" length="14.40" shape="3148.40,707.20 3148.40,692.80"/>
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" speed="13.89" length="14.40" shape="3151.60,692.80 3151.60,707.20"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="8.00" length="4.07" shape="3151.60,692.80 3151.05,696.65 3150.96,696.80"/>
    </edge>
    <edge id=":J2_6" function="internal">
        <lane id=":J2_6_0" index="0" speed="8.00" length="10.13" shape="3150.96,696.80 3149.40,699.40 3146.65,701.05 3142.80,701.60"/>
    </edge>
    <edge id=":J2_4" function="internal">
        <lane id=":J2_4_0" index="0" speed="6.51" length="9.03" shape="3142.80,698.40 3145.25,698.05 3147.00,697.00 3148.05,695.25 3148.40,692.80"/>
    </edge>
    <edge id=":J2_5" function="internal">
        <lane id=":J2_5_0" index="0" speed="8.00" length="14.19" shape="3142.80,698.40 3146.65,698.95 3149.40,700.60 3151.05,703.35 3151.60,707.20"/>
    </edge>
    <edge id=":J3_0" function="internal">
        <lane id=":J3_0_0" index="0" speed="6.51" length="9.03" shape="3148.40,1057.20 3148.05,1054.75 3147.00,1053.00 3145.25,1051.95 3142.80,1051.60"/>
    </edge>
    <edge id=":J3_1" function="internal">
        <lane id=":J3_1_0" index="0" speed="13.89" length="14.40" shape="3148.40,1057.20 3148.40,1042.80"/>
    </edge>
    <edge id=":J3_2" function="internal">
        <lane id=":J3_2_0" index="0" speed="13.89" length="14.40" shape="3151.60,1042.80 3151.60,1057.20"/>
    </edge>
    <edge id=":J3_3" function="internal">
        <lane id=":J3_3_0" index="0" speed="8.00" length="4.07" shape="3151.60,1042.80 3151.05,1046.65 3150.96,1046.80"/>
    </edge>
    <edge id=":J3_6" function="internal">
        <lane id=":J3_6_0" index="0" speed="8.00" length="10.13" shape="3150.96,1046.80 3149.40,1049.40 3146.65,1051.05 3142.80,1051.60"/>
    </edge>
    <edge id=":J3_4" function="internal">
        <lane id=":J3_4_0" index="0" speed="6.51" length="9.03" shape="3142.80,1048.40 3145.25,1048.05 3147.00,1047.00 3148.05,1045.25 3148.40,1042.80"/>
    </edge>
    <edge id=":J3_5" function="internal">
        <lane id=":J3_5_0" index="0" speed="8.00" length="14.19" shape="3142.80,1048.40 3146.65,1048.95 3149.40,1050.60 3151.05,1053.35 3151.60,1057.20"/>
    </edge>
    <edge id=":J4_0" function="internal">
        <lane id=":J4_0_0" index="0" speed="6.51" length="9.03" shape="3148.40,1407.20 3148.05,1404.75 3147.00,1403.00 3145.25,1401.95 3142.80,1401.60"/>
    </edge>
    <edge id=":J4_1" function="internal">
        <lane id=":J4_1_0" index="0" speed="13.89" length="14.40" shape="3148.40,1407.20 3148.40,1392.80"/>
    </edge>
    <edge id=":J4_2" function="internal">
        <lane id=":J4_2_0" index="0" speed="13.89" length="14.40" shape="3151.60,1392.80 3151.60,1407.20"/>
    </edge>
    <edge id=":J4_3" function="internal">
        <lane id=":J4_3_0" index="0" speed="8.00" length="4.07" shape="3151.60,1392.80 3151.05,1396.65 3150.96,1396.80"/>
    </edge>
    <edge id=":J4_6" function="internal">
        <lane id=":J4_6_0" index="0" speed="8.00" length="10.13" shape="3150.96,1396.80 3149.40,1399.40 3146.65,1401.05 3142.80,1401.60"/>
    </edge>
    <edge id=":J4_4" function="internal">
        <lane id=":J4_4_0" index="0" speed="6.51" length="9.03" shape="3142.80,1398.40 3145.25,1398.05 3147.00,1397.00 3148.05,1395.25 3148.40,1392.80"/>
    </edge>
    <edge id=":J4_5" function="internal">
        <lane id=":J4_5_0" index="0" speed="8.00" length="14.19" shape="3142.80,1398.40 3146.65,1398.95 3149.40,1400.60 3151.05,1403.35 3151.60,1407.20"/>
    </edge>
    <edge id=":J5_0" function="internal">
        <lane id=":J5_0_0" index="0" speed="6.51" length="9.03" shape="3148.40,1757.20 3148.05,1754.75 3147.00,1753.00 3145.25,1751.95 3142.80,1751.60"/>
    </edge>
    <edge id=":J5_1" function="internal">
        <lane id=":J5_1_0" index="0" speed="13.89" length="14.40" shape="3148.40,1757.20 3148.40,1742.80"/>
    </edge>
    <edge id=":J5_2" function="internal">
        <lane id=":J5_2_0" index="0" speed="13.89" length="14.40" shape="3151.60,1742.80 3151.60,1757.20"/>
    </edge>
    <edge id=":J5_3" function="internal">
        <lane id=":J5_3_0" index="0" speed="8.00" length="4.07" shape="3151.60,1742.80 3151.05,1746.65 3150.96,1746.80"/>
    </edge>
    <edge id=":J5_6" function="internal">
        <lane id=":J5_6_0" index="0" speed="8.00" length="10.13" shape="3150.96,1746.80 3149.40,1749.40 3146.65,1751.05 3142.80,1751.60"/>
    </edge>
    <edge id=":J5_4" function="internal">
        <lane id=":J5_4_0" index="0" speed="6.51" length="9.03" shape="3142.80,1748.40 3145.25,1748.05 3147.00,1747.00 3148.05,1745.25 3148.40,1742.80"/>
    </edge>
    <edge id=":J5_5" function="internal">
        <lane id=":J5_5_0" index="0" speed="8.00" length="14.19" shape="3142.80,1748.40 3146.65,1748.95 3149.40,1750.60 3151.05,1753.35 3151.60,1757.20"/>
    </edge>
    <edge id=":J6_0" function="internal">
        <lane id=":J6_0_0" index="0" speed="6.51" length="9.03" shape="3148.40,2107.20 3148.05,2104.75 3147.00,2103.00 3145.25,2101.95 3142.80,2101.60"/>
    </edge>
    <edge id=":J6_1" function="internal">
        <lane id=":J6_1_0" index="0" speed="13.89" length="14.40" shape="3148.40,2107.20 3148.40,2092.80"/>
    </edge>
    <edge id=":J6_2" function="internal">
        <lane id=":J6_2_0" index="0" speed="13.89" length="14.40" shape="3151.60,2092.80 3151.60,2107.20"/>
    </edge>
    <edge id=":J6_3" function="internal">
        <lane id=":J6_3_0" index="0" speed="8.00" length="4.07" shape="3151.60,2092.80 3151.05,2096.65 3150.96,2096.80"/>
    </edge>
    <edge id=":J6_6" function="internal">
        <lane id=":J6_6_0" index="0" speed="8.00" length="10.13" shape="3150.96,2096.80 3149.40,2099.40 3146.65,2101.05 3142.80,2101.60"/>
    </edge>
    <edge id=":J6_4" function="internal">
        <lane id=":J6_4_0" index="0" speed="6.51" length="9.03" shape="3142.80,2098.40 3145.25,2098.05 3147.00,2097.00 3148.05,2095.25 3148.40,2092.80"/>
    </edge>
    <edge id=":J6_5" function="internal">
        <lane id=":J6_5_0" index="0" speed="8.00" length="14.19" shape="3142.80,2098.40 3146.65,2098.95 3149.40,2100.60 3151.05,2103.35 3151.60,2107.20"/>
    </edge>
    <edge id=":J7_0" function="internal">
        <lane id=":J7_0_0" index="0" speed="6.51" length="9.03" shape="3148.40,2457.20 3148.05,2454.75 3147.00,2453.00 3145.25,2451.95 3142.80,2451.60"/>
    </edge>
    <edge id=":J7_1" function="internal">
        <lane id=":J7_1_0" index="0" speed="13.89" length="14.40" shape="3148.40,2457.20 3148.40,2442.80"/>
    </edge>
    <edge id=":J7_2" function="internal">
        <lane id=":J7_2_0" index="0" speed="13.89" length="14.40" shape="3151.60,2442.80 3151.60,2457.20"/>
    </edge>
    <edge id=":J7_3" function="internal">
        <lane id=":J7_3_0" index="0" speed="8.00" length="4.07" shape="3151.60,2442.80 3151.05,2446.65 3150.96,2446.80"/>
    </edge>
    <edge id=":J7_6" function="internal">
        <lane id=":J7_6_0" index="0" speed="8.00" length="10.13" shape="3150.96,2446.80 3149.40,2449.40 3146.65,2451.05 3142.80,2451.60"/>
    </edge>
    <edge id=":J7_4" function="internal">
        <lane id=":J7_4_0" index="0" speed="6.51" length="9.03" shape="3142.80,2448.40 3145.25,2448.05 3147.00,2447.00 3148.05,2445.25 3148.40,2442.80"/>
    </edge>
    <edge id=":J7_5" function="internal">
        <lane id=":J7_5_0" index="0" speed="8.00" length="14.19" shape="3142.80,2448.40 3146.65,2448.95 3149.40,2450.60 3151.05,2453.35 3151.60,2457.20"/>
    </edge>
    <edge id=":J8_0" function="internal">
        <lane id=":J8_0_0" index="0" speed="6.51" length="9.03" shape="3148.40,2807.20 3148.05,2804.75 3147.00,2803.00 3145.25,2801.95 3142.80,2801.60"/>
    </edge>
    <edge id=":J8_1" function="internal">
        <lane id=":J8_1_0" index="0" speed="13.89" length="14.40" shape="3148.40,2807.20 3148.40,2792.80"/>
    </edge>
    <edge id=":J8_2" function="internal">
        <lane id=":J8_2_0" index="0" speed="13.89" length="14.40" shape="3151.60,2792.80 3151.60,2807.20"/>
    </edge>
    <edge id=":J8_3" function="internal">
        <lane id=":J8_3_0" index="0" speed="8.00" length="4.07" shape="3151.60,2792.80 3151.05,2796.65 3150.96,2796.80"/>
    </edge>
    <edge id=":J8_6" function="internal">
        <lane id=":J8_6_0" index="0" speed="8.00" length="10.13" shape="3150.96,2796.80 3149.40,2799.40 3146.65,2801.05 3142.80,2801.60"/>
    </edge>
    <edge id=":J8_4" function="internal">
        <lane id=":J8_4_0" index="0" speed="6.51" length="9.03" shape="3142.80,2798.40 3145.25,2798.05 3147.00,2797.00 3148.05,2795.25 3148.40,2792.80"/>
    </edge>
    <edge id=":J8_5" function="internal">
        <lane id=":J8_5_0" index="0" speed="8.00" length="14.19" shape="3142.80,2798.40 3146.65,2798.95 3149.40,2800.60 3151.05,2803.35 3151.60,2807.20"/>
    </edge>
    <edge id=":J9_0" function="internal">
        <lane id=":J9_0_0" index="0" speed="6.08" length="7.74" shape="3151.60,3146.80 3151.30,3148.90 3150.40,3150.40 3148.90,3151.30 3146.80,3151.60"/>
    </edge>
    <edge id=":J9_1" function="internal">
        <lane id=":J9_1_0" index="0" speed="3.90" length="2.58" shape="3146.80,3148.40 3147.50,3148.30 3148.00,3148.00 3148.30,3147.50 3148.40,3146.80"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="339.60" shape="1.60,3.20 1.60,342.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="339.60" shape="3.20,-1.60 342.80,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="339.60" shape="-1.60,342.80 -1.60,3.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="335.60" shape="1.60,357.20 1.60,692.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="335.60" shape="7.20,348.40 342.80,348.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="335.60" shape="-1.60,692.80 -1.60,357.20"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="335.60" shape="1.60,707.20 1.60,1042.80"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="335.60" shape="7.20,698.40 342.80,698.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="335.60" shape="-1.60,1042.80 -1.60,707.20"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="335.60" shape="1.60,1057.20 1.60,1392.80"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="335.60" shape="7.20,1048.40 342.80,1048.40"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="335.60" shape="-1.60,1392.80 -1.60,1057.20"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="-1">
        <lane id="A4A5_0" index="0" speed="13.89" length="335.60" shape="1.60,1407.20 1.60,1742.80"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="335.60" shape="7.20,1398.40 342.80,1398.40"/>
    </edge>
    <edge id="A5A4" from="A5" to="A4" priority="-1">
        <lane id="A5A4_0" index="0" speed="13.89" length="335.60" shape="-1.60,1742.80 -1.60,1407.20"/>
    </edge>
    <edge id="A5A6" from="A5" to="A6" priority="-1">
        <lane id="A5A6_0" index="0" speed="13.89" length="335.60" shape="1.60,1757.20 1.60,2092.80"/>
    </edge>
    <edge id="A5B5" from="A5" to="B5" priority="-1">
        <lane id="A5B5_0" index="0" speed="13.89" length="335.60" shape="7.20,1748.40 342.80,1748.40"/>
    </edge>
    <edge id="A6A5" from="A6" to="A5" priority="-1">
        <lane id="A6A5_0" index="0" speed="13.89" length="335.60" shape="-1.60,2092.80 -1.60,1757.20"/>
    </edge>
    <edge id="A6A7" from="A6" to="A7" priority="-1">
        <lane id="A6A7_0" index="0" speed="13.89" length="335.60" shape="1.60,2107.20 1.60,2442.80"/>
    </edge>
    <edge id="A6B6" from="A6" to="B6" priority="-1">
        <lane id="A6B6_0" index="0" speed="13.89" length="335.60" shape="7.20,2098.40 342.80,2098.40"/>
    </edge>
    <edge id="A7A6" from="A7" to="A6" priority="-1">
        <lane id="A7A6_0" index="0" speed="13.89" length="335.60" shape="-1.60,2442.80 -1.60,2107.20"/>
    </edge>
    <edge id="A7A8" from="A7" to="A8" priority="-1">
        <lane id="A7A8_0" index="0" speed="13.89" length="335.60" shape="1.60,2457.20 1.60,2792.80"/>
    </edge>
    <edge id="A7B7" from="A7" to="B7" priority="-1">
        <lane id="A7B7_0" index="0" speed="13.89" length="335.60" shape="7.20,2448.40 342.80,2448.40"/>
    </edge>
    <edge id="A8A7" from="A8" to="A7" priority="-1">
        <lane id="A8A7_0" index="0" speed="13.89" length="335.60" shape="-1.60,2792.80 -1.60,2457.20"/>
    </edge>
    <edge id="A8A9" from="A8" to="A9" priority="-1">
        <lane id="A8A9_0" index="0" speed="13.89" length="339.60" shape="1.60,2807.20 1.60,3146.80"/>
    </edge>
    <edge id="A8B8" from="A8" to="B8" priority="-1">
        <lane id="A8B8_0" index="0" speed="13.89" length="335.60" shape="7.20,2798.40 342.80,2798.40"/>
    </edge>
    <edge id="A9A8" from="A9" to="A8" priority="-1">
        <lane id="A9A8_0" index="0" speed="13.89" length="339.60" shape="-1.60,3146.80 -1.60,2807.20"/>
    </edge>
    <edge id="A9B9" from="A9" to="B9" priority="-1">
        <lane id="A9B9_0" index="0" speed="13.89" length="339.60" shape="3.20,3148.40 342.80,3148.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="339.60" shape="342.80,1.60 3.20,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="335.60" shape="351.60,7.20 351.60,342.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="335.60" shape="357.20,-1.60 692.80,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="335.60" shape="342.80,351.60 7.20,351.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="335.60" shape="348.40,342.80 348.40,7.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="335.60" shape="351.60,357.20 351.60,692.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="335.60" shape="357.20,348.40 692.80,348.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="335.60" shape="342.80,701.60 7.20,701.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="335.60" shape="348.40,692.80 348.40,357.20"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="335.60" shape="351.60,707.20 351.60,1042.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="335.60" shape="357.20,698.40 692.80,698.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="335.60" shape="342.80,1051.60 7.20,1051.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="335.60" shape="348.40,1042.80 348.40,707.20"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="335.60" shape="351.60,1057.20 351.60,1392.80"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="335.60" shape="357.20,1048.40 692.80,1048.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="335.60" shape="342.80,1401.60 7.20,1401.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="335.60" shape="348.40,1392.80 348.40,1057.20"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="335.60" shape="351.60,1407.20 351.60,1742.80"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="335.60" shape="357.20,1398.40 692.80,1398.40"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="-1">
        <lane id="B5A5_0" index="0" speed="13.89" length="335.60" shape="342.80,1751.60 7.20,1751.60"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="335.60" shape="348.40,1742.80 348.40,1407.20"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="335.60" shape="351.60,1757.20 351.60,2092.80"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="335.60" shape="357.20,1748.40 692.80,1748.40"/>
    </edge>
    <edge id="B6A6" from="B6" to="A6" priority="-1">
        <lane id="B6A6_0" index="0" speed="13.89" length="335.60" shape="342.80,2101.60 7.20,2101.60"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="335.60" shape="348.40,2092.80 348.40,1757.20"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="-1">
        <lane id="B6B7_0" index="0" speed="13.89" length="335.60" shape="351.60,2107.20 351.60,2442.80"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="335.60" shape="357.20,2098.40 692.80,2098.40"/>
    </edge>
    <edge id="B7A7" from="B7" to="A7" priority="-1">
        <lane id="B7A7_0" index="0" speed="13.89" length="335.60" shape="342.80,2451.60 7.20,2451.60"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="-1">
        <lane id="B7B6_0" index="0" speed="13.89" length="335.60" shape="348.40,2442.80 348.40,2107.20"/>
    </edge>
    <edge id="B7B8" from="B7" to="B8" priority="-1">
        <lane id="B7B8_0" index="0" speed="13.89" length="335.60" shape="351.60,2457.20 351.60,2792.80"/>
    </edge>
    <edge id="B7C7" from="B7" to="C7" priority="-1">
        <lane id="B7C7_0" index="0" speed="13.89" length="335.60" shape="357.20,2448.40 692.80,2448.40"/>
    </edge>
    <edge id="B8A8" from="B8" to="A8" priority="-1">
        <lane id="B8A8_0" index="0" speed="13.89" length="335.60" shape="342.80,2801.60 7.20,2801.60"/>
    </edge>
    <edge id="B8B7" from="B8" to="B7" priority="-1">
        <lane id="B8B7_0" index="0" speed="13.89" length="335.60" shape="348.40,2792.80 348.40,2457.20"/>
    </edge>
    <edge id="B8B9" from="B8" to="B9" priority="-1">
        <lane id="B8B9_0" index="0" speed="13.89" length="335.60" shape="351.60,2807.20 351.60,3142.80"/>
    </edge>
    <edge id="B8C8" from="B8" to="C8" priority="-1">
        <lane id="B8C8_0" index="0" speed="13.89" length="335.60" shape="357.20,2798.40 692.80,2798.40"/>
    </edge>
    <edge id="B9A9" from="B9" to="A9" priority="-1">
        <lane id="B9A9_0" index="0" speed="13.89" length="339.60" shape="342.80,3151.60 3.20,3151.60"/>
    </edge>
    <edge id="B9B8" from="B9" to="B8" priority="-1">
        <lane id="B9B8_0" index="0" speed="13.89" length="335.60" shape="348.40,3142.80 348.40,2807.20"/>
    </edge>
    <edge id="B9C9" from="B9" to="C9" priority="-1">
        <lane id="B9C9_0" index="0" speed="13.89" length="335.60" shape="357.20,3148.40 692.80,3148.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="335.60" shape="692.80,1.60 357.20,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="335.60" shape="701.60,7.20 701.60,342.80"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="335.60" shape="707.20,-1.60 1042.80,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="335.60" shape="692.80,351.60 357.20,351.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="335.60" shape="698.40,342.80 698.40,7.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="335.60" shape="701.60,357.20 701.60,692.80"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="335.60" shape="707.20,348.40 1042.80,348.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="335.60" shape="692.80,701.60 357.20,701.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="335.60" shape="698.40,692.80 698.40,357.20"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="335.60" shape="701.60,707.20 701.60,1042.80"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="335.60" shape="707.20,698.40 1042.80,698.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="335.60" shape="692.80,1051.60 357.20,1051.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="335.60" shape="698.40,1042.80 698.40,707.20"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="335.60" shape="701.60,1057.20 701.60,1392.80"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="335.60" shape="707.20,1048.40 1042.80,1048.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="335.60" shape="692.80,1401.60 357.20,1401.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="335.60" shape="698.40,1392.80 698.40,1057.20"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="335.60" shape="701.60,1407.20 701.60,1742.80"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="335.60" shape="707.20,1398.40 1042.80,1398.40"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="335.60" shape="692.80,1751.60 357.20,1751.60"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="335.60" shape="698.40,1742.80 698.40,1407.20"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="335.60" shape="701.60,1757.20 701.60,2092.80"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="335.60" shape="707.20,1748.40 1042.80,1748.40"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="335.60" shape="692.80,2101.60 357.20,2101.60"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="335.60" shape="698.40,2092.80 698.40,1757.20"/>
    </edge>
    <edge id="C6C7" from="C6" to="C7" priority="-1">
        <lane id="C6C7_0" index="0" speed="13.89" length="335.60" shape="701.60,2107.20 701.60,2442.80"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="335.60" shape="707.20,2098.40 1042.80,2098.40"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="-1">
        <lane id="C7B7_0" index="0" speed="13.89" length="335.60" shape="692.80,2451.60 357.20,2451.60"/>
    </edge>
    <edge id="C7C6" from="C7" to="C6" priority="-1">
        <lane id="C7C6_0" index="0" speed="13.89" length="335.60" shape="698.40,2442.80 698.40,2107.20"/>
    </edge>
    <edge id="C7C8" from="C7" to="C8" priority="-1">
        <lane id="C7C8_0" index="0" speed="13.89" length="335.60" shape="701.60,2457.20 701.60,2792.80"/>
    </edge>
    <edge id="C7D7" from="C7" to="D7" priority="-1">
        <lane id="C7D7_0" index="0" speed="13.89" length="335.60" shape="707.20,2448.40 1042.80,2448.40"/>
    </edge>
    <edge id="C8B8" from="C8" to="B8" priority="-1">
        <lane id="C8B8_0" index="0" speed="13.89" length="335.60" shape="692.80,2801.60 357.20,2801.60"/>
    </edge>
    <edge id="C8C7" from="C8" to="C7" priority="-1">
        <lane id="C8C7_0" index="0" speed="13.89" length="335.60" shape="698.40,2792.80 698.40,2457.20"/>
    </edge>
    <edge id="C8C9" from="C8" to="C9" priority="-1">
        <lane id="C8C9_0" index="0" speed="13.89" length="335.60" shape="701.60,2807.20 701.60,3142.80"/>
    </edge>
    <edge id="C8D8" from="C8" to="D8" priority="-1">
        <lane id="C8D8_0" index="0" speed="13.89" length="335.60" shape="707.20,2798.40 1042.80,2798.40"/>
    </edge>
    <edge id="C9B9" from="C9" to="B9" priority="-1">
        <lane id="C9B9_0" index="0" speed="13.89" length="335.60" shape="692.80,3151.60 357.20,3151.60"/>
    </edge>
    <edge id="C9C8" from="C9" to="C8" priority="-1">
        <lane id="C9C8_0" index="0" speed="13.89" length="335.60" shape="698.40,3142.80 698.40,2807.20"/>
    </edge>
    <edge id="C9D9" from="C9" to="D9" priority="-1">
        <lane id="C9D9_0" index="0" speed="13.89" length="335.60" shape="707.20,3148.40 1042.80,3148.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="335.60" shape="1042.80,1.60 707.20,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="335.60" shape="1051.60,7.20 1051.60,342.80"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="335.60" shape="1057.20,-1.60 1392.80,-1.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="335.60" shape="1042.80,351.60 707.20,351.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="335.60" shape="1048.40,342.80 1048.40,7.20"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="335.60" shape="1051.60,357.20 1051.60,692.80"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="335.60" shape="1057.20,348.40 1392.80,348.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="335.60" shape="1042.80,701.60 707.20,701.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="335.60" shape="1048.40,692.80 1048.40,357.20"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="335.60" shape="1051.60,707.20 1051.60,1042.80"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="335.60" shape="1057.20,698.40 1392.80,698.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="335.60" shape="1042.80,1051.60 707.20,1051.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="335.60" shape="1048.40,1042.80 1048.40,707.20"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="335.60" shape="1051.60,1057.20 1051.60,1392.80"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="335.60" shape="1057.20,1048.40 1392.80,1048.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="335.60" shape="1042.80,1401.60 707.20,1401.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="335.60" shape="1048.40,1392.80 1048.40,1057.20"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="335.60" shape="1051.60,1407.20 1051.60,1742.80"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="335.60" shape="1057.20,1398.40 1392.80,1398.40"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="335.60" shape="1042.80,1751.60 707.20,1751.60"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="335.60" shape="1048.40,1742.80 1048.40,1407.20"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="335.60" shape="1051.60,1757.20 1051.60,2092.80"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="13.89" length="335.60" shape="1057.20,1748.40 1392.80,1748.40"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="13.89" length="335.60" shape="1042.80,2101.60 707.20,2101.60"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="13.89" length="335.60" shape="1048.40,2092.80 1048.40,1757.20"/>
    </edge>
    <edge id="D6D7" from="D6" to="D7" priority="-1">
        <lane id="D6D7_0" index="0" speed="13.89" length="335.60" shape="1051.60,2107.20 1051.60,2442.80"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="13.89" length="335.60" shape="1057.20,2098.40 1392.80,2098.40"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="-1">
        <lane id="D7C7_0" index="0" speed="13.89" length="335.60" shape="1042.80,2451.60 707.20,2451.60"/>
    </edge>
    <edge id="D7D6" from="D7" to="D6" priority="-1">
        <lane id="D7D6_0" index="0" speed="13.89" length="335.60" shape="1048.40,2442.80 1048.40,2107.20"/>
    </edge>
    <edge id="D7D8" from="D7" to="D8" priority="-1">
        <lane id="D7D8_0" index="0" speed="13.89" length="335.60" shape="1051.60,2457.20 1051.60,2792.80"/>
    </edge>
    <edge id="D7E7" from="D7" to="E7" priority="-1">
        <lane id="D7E7_0" index="0" speed="13.89" length="335.60" shape="1057.20,2448.40 1392.80,2448.40"/>
    </edge>
    <edge id="D8C8" from="D8" to="C8" priority="-1">
        <lane id="D8C8_0" index="0" speed="13.89" length="335.60" shape="1042.80,2801.60 707.20,2801.60"/>
    </edge>
    <edge id="D8D7" from="D8" to="D7" priority="-1">
        <lane id="D8D7_0" index="0" speed="13.89" length="335.60" shape="1048.40,2792.80 1048.40,2457.20"/>
    </edge>
    <edge id="D8D9" from="D8" to="D9" priority="-1">
        <lane id="D8D9_0" index="0" speed="13.89" length="335.60" shape="1051.60,2807.20 1051.60,3142.80"/>
    </edge>
    <edge id="D8E8" from="D8" to="E8" priority="-1">
        <lane id="D8E8_0" index="0" speed="13.89" length="335.60" shape="1057.20,2798.40 1392.80,2798.40"/>
    </edge>
    <edge id="D9C9" from="D9" to="C9" priority="-1">
        <lane id="D9C9_0" index="0" speed="13.89" length="335.60" shape="1042.80,3151.60 707.20,3151.60"/>
    </edge>
    <edge id="D9D8" from="D9" to="D8" priority="-1">
        <lane id="D9D8_0" index="0" speed="13.89" length="335.60" shape="1048.40,3142.80 1048.40,2807.20"/>
    </edge>
    <edge id="D9E9" from="D9" to="E9" priority="-1">
        <lane id="D9E9_0" index="0" speed="13.89" length="335.60" shape="1057.20,3148.40 1392.80,3148.40"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="335.60" shape="1392.80,1.60 1057.20,1.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="335.60" shape="1401.60,7.20 1401.60,342.80"/>
    </edge>
    <edge id="E0F0" from="E0" to="F0" priority="-1">
        <lane id="E0F0_0" index="0" speed="13.89" length="335.60" shape="1407.20,-1.60 1742.80,-1.60"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="335.60" shape="1392.80,351.60 1057.20,351.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="335.60" shape="1398.40,342.80 1398.40,7.20"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="335.60" shape="1401.60,357.20 1401.60,692.80"/>
    </edge>
    <edge id="E1F1" from="E1" to="F1" priority="-1">
        <lane id="E1F1_0" index="0" speed="13.89" length="335.60" shape="1407.20,348.40 1742.80,348.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="335.60" shape="1392.80,701.60 1057.20,701.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="335.60" shape="1398.40,692.80 1398.40,357.20"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="335.60" shape="1401.60,707.20 1401.60,1042.80"/>
    </edge>
    <edge id="E2F2" from="E2" to="F2" priority="-1">
        <lane id="E2F2_0" index="0" speed="13.89" length="335.60" shape="1407.20,698.40 1742.80,698.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="335.60" shape="1392.80,1051.60 1057.20,1051.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="335.60" shape="1398.40,1042.80 1398.40,707.20"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="335.60" shape="1401.60,1057.20 1401.60,1392.80"/>
    </edge>
    <edge id="E3F3" from="E3" to="F3" priority="-1">
        <lane id="E3F3_0" index="0" speed="13.89" length="335.60" shape="1407.20,1048.40 1742.80,1048.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="335.60" shape="1392.80,1401.60 1057.20,1401.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="335.60" shape="1398.40,1392.80 1398.40,1057.20"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="335.60" shape="1401.60,1407.20 1401.60,1742.80"/>
    </edge>
    <edge id="E4F4" from="E4" to="F4" priority="-1">
        <lane id="E4F4_0" index="0" speed="13.89" length="335.60" shape="1407.20,1398.40 1742.80,1398.40"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="335.60" shape="1392.80,1751.60 1057.20,1751.60"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="335.60" shape="1398.40,1742.80 1398.40,1407.20"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="13.89" length="335.60" shape="1401.60,1757.20 1401.60,2092.80"/>
    </edge>
    <edge id="E5F5" from="E5" to="F5" priority="-1">
        <lane id="E5F5_0" index="0" speed="13.89" length="335.60" shape="1407.20,1748.40 1742.80,1748.40"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" speed="13.89" length="335.60" shape="1392.80,2101.60 1057.20,2101.60"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="13.89" length="335.60" shape="1398.40,2092.80 1398.40,1757.20"/>
    </edge>
    <edge id="E6E7" from="E6" to="E7" priority="-1">
        <lane id="E6E7_0" index="0" speed="13.89" length="335.60" shape="1401.60,2107.20 1401.60,2442.80"/>
    </edge>
    <edge id="E6F6" from="E6" to="F6" priority="-1">
        <lane id="E6F6_0" index="0" speed="13.89" length="335.60" shape="1407.20,2098.40 1742.80,2098.40"/>
    </edge>
    <edge id="E7D7" from="E7" to="D7" priority="-1">
        <lane id="E7D7_0" index="0" speed="13.89" length="335.60" shape="1392.80,2451.60 1057.20,2451.60"/>
    </edge>
    <edge id="E7E6" from="E7" to="E6" priority="-1">
        <lane id="E7E6_0" index="0" speed="13.89" length="335.60" shape="1398.40,2442.80 1398.40,2107.20"/>
    </edge>
    <edge id="E7E8" from="E7" to="E8" priority="-1">
        <lane id="E7E8_0" index="0" speed="13.89" length="335.60" shape="1401.60,2457.20 1401.60,2792.80"/>
    </edge>
    <edge id="E7F7" from="E7" to="F7" priority="-1">
        <lane id="E7F7_0" index="0" speed="13.89" length="335.60" shape="1407.20,2448.40 1742.80,2448.40"/>
    </edge>
    <edge id="E8D8" from="E8" to="D8" priority="-1">
        <lane id="E8D8_0" index="0" speed="13.89" length="335.60" shape="1392.80,2801.60 1057.20,2801.60"/>
    </edge>
    <edge id="E8E7" from="E8" to="E7" priority="-1">
        <lane id="E8E7_0" index="0" speed="13.89" length="335.60" shape="1398.40,2792.80 1398.40,2457.20"/>
    </edge>
    <edge id="E8E9" from="E8" to="E9" priority="-1">
        <lane id="E8E9_0" index="0" speed="13.89" length="335.60" shape="1401.60,2807.20 1401.60,3142.80"/>
    </edge>
    <edge id="E8F8" from="E8" to="F8" priority="-1">
        <lane id="E8F8_0" index="0" speed="13.89" length="335.60" shape="1407.20,2798.40 1742.80,2798.40"/>
    </edge>
    <edge id="E9D9" from="E9" to="D9" priority="-1">
        <lane id="E9D9_0" index="0" speed="13.89" length="335.60" shape="1392.80,3151.60 1057.20,3151.60"/>
    </edge>
    <edge id="E9E8" from="E9" to="E8" priority="-1">
        <lane id="E9E8_0" index="0" speed="13.89" length="335.60" shape="1398.40,3142.80 1398.40,2807.20"/>
    </edge>
    <edge id="E9F9" from="E9" to="F9" priority="-1">
        <lane id="E9F9_0" index="0" speed="13.89" length="335.60" shape="1407.20,3148.40 1742.80,3148.40"/>
    </edge>
    <edge id="F0E0" from="F0" to="E0" priority="-1">
        <lane id="F0E0_0" index="0" speed="13.89" length="335.60" shape="1742.80,1.60 1407.20,1.60"/>
    </edge>
    <edge id="F0F1" from="F0" to="F1" priority="-1">
        <lane id="F0F1_0" index="0" speed="13.89" length="335.60" shape="1751.60,7.20 1751.60,342.80"/>
    </edge>
    <edge id="F0G0" from="F0" to="G0" priority="-1">
        <lane id="F0G0_0" index="0" speed="13.89" length="335.60" shape="1757.20,-1.60 2092.80,-1.60"/>
    </edge>
    <edge id="F1E1" from="F1" to="E1" priority="-1">
        <lane id="F1E1_0" index="0" speed="13.89" length="335.60" shape="1742.80,351.60 1407.20,351.60"/>
    </edge>
    <edge id="F1F0" from="F1" to="F0" priority="-1">
        <lane id="F1F0_0" index="0" speed="13.89" length="335.60" shape="1748.40,342.80 1748.40,7.20"/>
    </edge>
    <edge id="F1F2" from="F1" to="F2" priority="-1">
        <lane id="F1F2_0" index="0" speed="13.89" length="335.60" shape="1751.60,357.20 1751.60,692.80"/>
    </edge>
    <edge id="F1G1" from="F1" to="G1" priority="-1">
        <lane id="F1G1_0" index="0" speed="13.89" length="335.60" shape="1757.20,348.40 2092.80,348.40"/>
    </edge>
    <edge id="F2E2" from="F2" to="E2" priority="-1">
        <lane id="F2E2_0" index="0" speed="13.89" length="335.60" shape="1742.80,701.60 1407.20,701.60"/>
    </edge>
    <edge id="F2F1" from="F2" to="F1" priority="-1">
        <lane id="F2F1_0" index="0" speed="13.89" length="335.60" shape="1748.40,692.80 1748.40,357.20"/>
    </edge>
    <edge id="F2F3" from="F2" to="F3" priority="-1">
        <lane id="F2F3_0" index="0" speed="13.89" length="335.60" shape="1751.60,707.20 1751.60,1042.80"/>
    </edge>
    <edge id="F2G2" from="F2" to="G2" priority="-1">
        <lane id="F2G2_0" index="0" speed="13.89" length="335.60" shape="1757.20,698.40 2092.80,698.40"/>
    </edge>
    <edge id="F3E3" from="F3" to="E3" priority="-1">
        <lane id="F3E3_0" index="0" speed="13.89" length="335.60" shape="1742.80,1051.60 1407.20,1051.60"/>
    </edge>
    <edge id="F3F2" from="F3" to="F2" priority="-1">
        <lane id="F3F2_0" index="0" speed="13.89" length="335.60" shape="1748.40,1042.80 1748.40,707.20"/>
    </edge>
    <edge id="F3F4" from="F3" to="F4" priority="-1">
        <lane id="F3F4_0" index="0" speed="13.89" length="335.60" shape="1751.60,1057.20 1751.60,1392.80"/>
    </edge>
    <edge id="F3G3" from="F3" to="G3" priority="-1">
        <lane id="F3G3_0" index="0" speed="13.89" length="335.60" shape="1757.20,1048.40 2092.80,1048.40"/>
    </edge>
    <edge id="F4E4" from="F4" to="E4" priority="-1">
        <lane id="F4E4_0" index="0" speed="13.89" length="335.60" shape="1742.80,1401.60 1407.20,1401.60"/>
    </edge>
    <edge id="F4F3" from="F4" to="F3" priority="-1">
        <lane id="F4F3_0" index="0" speed="13.89" length="335.60" shape="1748.40,1392.80 1748.40,1057.20"/>
    </edge>
    <edge id="F4F5" from="F4" to="F5" priority="-1">
        <lane id="F4F5_0" index="0" speed="13.89" length="335.60" shape="1751.60,1407.20 1751.60,1742.80"/>
    </edge>
    <edge id="F4G4" from="F4" to="G4" priority="-1">
        <lane id="F4G4_0" index="0" speed="13.89" length="335.60" shape="1757.20,1398.40 2092.80,1398.40"/>
    </edge>
    <edge id="F5E5" from="F5" to="E5" priority="-1">
        <lane id="F5E5_0" index="0" speed="13.89" length="335.60" shape="1742.80,1751.60 1407.20,1751.60"/>
    </edge>
    <edge id="F5F4" from="F5" to="F4" priority="-1">
        <lane id="F5F4_0" index="0" speed="13.89" length="335.60" shape="1748.40,1742.80 1748.40,1407.20"/>
    </edge>
    <edge id="F5F6" from="F5" to="F6" priority="-1">
        <lane id="F5F6_0" index="0" speed="13.89" length="335.60" shape="1751.60,1757.20 1751.60,2092.80"/>
    </edge>
    <edge id="F5G5" from="F5" to="G5" priority="-1">
        <lane id="F5G5_0" index="0" speed="13.89" length="335.60" shape="1757.20,1748.40 2092.80,1748.40"/>
    </edge>
    <edge id="F6E6" from="F6" to="E6" priority="-1">
        <lane id="F6E6_0" index="0" speed="13.89" length="335.60" shape="1742.80,2101.60 1407.20,2101.60"/>
    </edge>
    <edge id="F6F5" from="F6" to="F5" priority="-1">
        <lane id="F6F5_0" index="0" speed="13.89" length="335.60" shape="1748.40,2092.80 1748.40,1757.20"/>
    </edge>
    <edge id="F6F7" from="F6" to="F7" priority="-1">
        <lane id="F6F7_0" index="0" speed="13.89" length="335.60" shape="1751.60,2107.20 1751.60,2442.80"/>
    </edge>
    <edge id="F6G6" from="F6" to="G6" priority="-1">
        <lane id="F6G6_0" index="0" speed="13.89" length="335.60" shape="1757.20,2098.40 2092.80,2098.40"/>
    </edge>
    <edge id="F7E7" from="F7" to="E7" priority="-1">
        <lane id="F7E7_0" index="0" speed="13.89" length="335.60" shape="1742.80,2451.60 1407.20,2451.60"/>
    </edge>
    <edge id="F7F6" from="F7" to="F6" priority="-1">
        <lane id="F7F6_0" index="0" speed="13.89" length="335.60" shape="1748.40,2442.80 1748.40,2107.20"/>
    </edge>
    <edge id="F7F8" from="F7" to="F8" priority="-1">
        <lane id="F7F8_0" index="0" speed="13.89" length="335.60" shape="1751.60,2457.20 1751.60,2792.80"/>
    </edge>
    <edge id="F7G7" from="F7" to="G7" priority="-1">
        <lane id="F7G7_0" index="0" speed="13.89" length="335.60" shape="1757.20,2448.40 2092.80,2448.40"/>
    </edge>
    <edge id="F8E8" from="F8" to="E8" priority="-1">
        <lane id="F8E8_0" index="0" speed="13.89" length="335.60" shape="1742.80,2801.60 1407.20,2801.60"/>
    </edge>
    <edge id="F8F7" from="F8" to="F7" priority="-1">
        <lane id="F8F7_0" index="0" speed="13.89" length="335.60" shape="1748.40,2792.80 1748.40,2457.20"/>
    </edge>
    <edge id="F8F9" from="F8" to="F9" priority="-1">
        <lane id="F8F9_0" index="0" speed="13.89" length="335.60" shape="1751.60,2807.20 1751.60,3142.80"/>
    </edge>
    <edge id="F8G8" from="F8" to="G8" priority="-1">
        <lane id="F8G8_0" index="0" speed="13.89" length="335.60" shape="1757.20,2798.40 2092.80,2798.40"/>
    </edge>
    <edge id="F9E9" from="F9" to="E9" priority="-1">
        <lane id="F9E9_0" index="0" speed="13.89" length="335.60" shape="1742.80,3151.60 1407.20,3151.60"/>
    </edge>
    <edge id="F9F8" from="F9" to="F8" priority="-1">
        <lane id="F9F8_0" index="0" speed="13.89" length="335.60" shape="1748.40,3142.80 1748.40,2807.20"/>
    </edge>
    <edge id="F9G9" from="F9" to="G9" priority="-1">
        <lane id="F9G9_0" index="0" speed="13.89" length="335.60" shape="1757.20,3148.40 2092.80,3148.40"/>
    </edge>
    <edge id="G0F0" from="G0" to="F0" priority="-1">
        <lane id="G0F0_0" index="0" speed="13.89" length="335.60" shape="2092.80,1.60 1757.20,1.60"/>
    </edge>
    <edge id="G0G1" from="G0" to="G1" priority="-1">
        <lane id="G0G1_0" index="0" speed="13.89" length="335.60" shape="2101.60,7.20 2101.60,342.80"/>
    </edge>
    <edge id="G0H0" from="G0" to="H0" priority="-1">
        <lane id="G0H0_0" index="0" speed="13.89" length="335.60" shape="2107.20,-1.60 2442.80,-1.60"/>
    </edge>
    <edge id="G1F1" from="G1" to="F1" priority="-1">
        <lane id="G1F1_0" index="0" speed="13.89" length="335.60" shape="2092.80,351.60 1757.20,351.60"/>
    </edge>
    <edge id="G1G0" from="G1" to="G0" priority="-1">
        <lane id="G1G0_0" index="0" speed="13.89" length="335.60" shape="2098.40,342.80 2098.40,7.20"/>
    </edge>
    <edge id="G1G2" from="G1" to="G2" priority="-1">
        <lane id="G1G2_0" index="0" speed="13.89" length="335.60" shape="2101.60,357.20 2101.60,692.80"/>
    </edge>
    <edge id="G1H1" from="G1" to="H1" priority="-1">
        <lane id="G1H1_0" index="0" speed="13.89" length="335.60" shape="2107.20,348.40 2442.80,348.40"/>
    </edge>
    <edge id="G2F2" from="G2" to="F2" priority="-1">
        <lane id="G2F2_0" index="0" speed="13.89" length="335.60" shape="2092.80,701.60 1757.20,701.60"/>
    </edge>
    <edge id="G2G1" from="G2" to="G1" priority="-1">
        <lane id="G2G1_0" index="0" speed="13.89" length="335.60" shape="2098.40,692.80 2098.40,357.20"/>
    </edge>
    <edge id="G2G3" from="G2" to="G3" priority="-1">
        <lane id="G2G3_0" index="0" speed="13.89" length="335.60" shape="2101.60,707.20 2101.60,1042.80"/>
    </edge>
    <edge id="G2H2" from="G2" to="H2" priority="-1">
        <lane id="G2H2_0" index="0" speed="13.89" length="335.60" shape="2107.20,698.40 2442.80,698.40"/>
    </edge>
    <edge id="G3F3" from="G3" to="F3" priority="-1">
        <lane id="G3F3_0" index="0" speed="13.89" length="335.60" shape="2092.80,1051.60 1757.20,1051.60"/>
    </edge>
    <edge id="G3G2" from="G3" to="G2" priority="-1">
        <lane id="G3G2_0" index="0" speed="13.89" length="335.60" shape="2098.40,1042.80 2098.40,707.20"/>
    </edge>
    <edge id="G3G4" from="G3" to="G4" priority="-1">
        <lane id="G3G4_0" index="0" speed="13.89" length="335.60" shape="2101.60,1057.20 2101.60,1392.80"/>
    </edge>
    <edge id="G3H3" from="G3" to="H3" priority="-1">
        <lane id="G3H3_0" index="0" speed="13.89" length="335.60" shape="2107.20,1048.40 2442.80,1048.40"/>
    </edge>
    <edge id="G4F4" from="G4" to="F4" priority="-1">
        <lane id="G4F4_0" index="0" speed="13.89" length="335.60" shape="2092.80,1401.60 1757.20,1401.60"/>
    </edge>
    <edge id="G4G3" from="G4" to="G3" priority="-1">
        <lane id="G4G3_0" index="0" speed="13.89" length="335.60" shape="2098.40,1392.80 2098.40,1057.20"/>
    </edge>
    <edge id="G4G5" from="G4" to="G5" priority="-1">
        <lane id="G4G5_0" index="0" speed="13.89" length="335.60" shape="2101.60,1407.20 2101.60,1742.80"/>
    </edge>
    <edge id="G4H4" from="G4" to="H4" priority="-1">
        <lane id="G4H4_0" index="0" speed="13.89" length="335.60" shape="2107.20,1398.40 2442.80,1398.40"/>
    </edge>
    <edge id="G5F5" from="G5" to="F5" priority="-1">
        <lane id="G5F5_0" index="0" speed="13.89" length="335.60" shape="2092.80,1751.60 1757.20,1751.60"/>
    </edge>
    <edge id="G5G4" from="G5" to="G4" priority="-1">
        <lane id="G5G4_0" index="0" speed="13.89" length="335.60" shape="2098.40,1742.80 2098.40,1407.20"/>
    </edge>
    <edge id="G5G6" from="G5" to="G6" priority="-1">
        <lane id="G5G6_0" index="0" speed="13.89" length="335.60" shape="2101.60,1757.20 2101.60,2092.80"/>
    </edge>
    <edge id="G5H5" from="G5" to="H5" priority="-1">
        <lane id="G5H5_0" index="0" speed="13.89" length="335.60" shape="2107.20,1748.40 2442.80,1748.40"/>
    </edge>
    <edge id="G6F6" from="G6" to="F6" priority="-1">
        <lane id="G6F6_0" index="0" speed="13.89" length="335.60" shape="2092.80,2101.60 1757.20,2101.60"/>
    </edge>
    <edge id="G6G5" from="G6" to="G5" priority="-1">
        <lane id="G6G5_0" index="0" speed="13.89" length="335.60" shape="2098.40,2092.80 2098.40,1757.20"/>
    </edge>
    <edge id="G6G7" from="G6" to="G7" priority="-1">
        <lane id="G6G7_0" index="0" speed="13.89" length="335.60" shape="2101.60,2107.20 2101.60,2442.80"/>
    </edge>
    <edge id="G6H6" from="G6" to="H6" priority="-1">
        <lane id="G6H6_0" index="0" speed="13.89" length="335.60" shape="2107.20,2098.40 2442.80,2098.40"/>
    </edge>
    <edge id="G7F7" from="G7" to="F7" priority="-1">
        <lane id="G7F7_0" index="0" speed="13.89" length="335.60" shape="2092.80,2451.60 1757.20,2451.60"/>
    </edge>
    <edge id="G7G6" from="G7" to="G6" priority="-1">
        <lane id="G7G6_0" index="0" speed="13.89" length="335.60" shape="2098.40,2442.80 2098.40,2107.20"/>
    </edge>
    <edge id="G7G8" from="G7" to="G8" priority="-1">
        <lane id="G7G8_0" index="0" speed="13.89" length="335.60" shape="2101.60,2457.20 2101.60,2792.80"/>
    </edge>
    <edge id="G7H7" from="G7" to="H7" priority="-1">
        <lane id="G7H7_0" index="0" speed="13.89" length="335.60" shape="2107.20,2448.40 2442.80,2448.40"/>
    </edge>
    <edge id="G8F8" from="G8" to="F8" priority="-1">
        <lane id="G8F8_0" index="0" speed="13.89" length="335.60" shape="2092.80,2801.60 1757.20,2801.60"/>
    </edge>
    <edge id="G8G7" from="G8" to="G7" priority="-1">
        <lane id="G8G7_0" index="0" speed="13.89" length="335.60" shape="2098.40,2792.80 2098.40,2457.20"/>
    </edge>
    <edge id="G8G9" from="G8" to="G9" priority="-1">
        <lane id="G8G9_0" index="0" speed="13.89" length="335.60" shape="2101.60,2807.20 2101.60,3142.80"/>
    </edge>
    <edge id="G8H8" from="G8" to="H8" priority="-1">
        <lane id="G8H8_0" index="0" speed="13.89" length="335.60" shape="2107.20,2798.40 2442.80,2798.40"/>
    </edge>
    <edge id="G9F9" from="G9" to="F9" priority="-1">
        <lane id="G9F9_0" index="0" speed="13.89" length="335.60" shape="2092.80,3151.60 1757.20,3151.60"/>
    </edge>
    <edge id="G9G8" from="G9" to="G8" priority="-1">
        <lane id="G9G8_0" index="0" speed="13.89" length="335.60" shape="2098.40,3142.80 2098.40,2807.20"/>
    </edge>
    <edge id="G9H9" from="G9" to="H9" priority="-1">
        <lane id="G9H9_0" index="0" speed="13.89" length="335.60" shape="2107.20,3148.40 2442.80,3148.40"/>
    </edge>
    <edge id="H0G0" from="H0" to="G0" priority="-1">
        <lane id="H0G0_0" index="0" speed="13.89" length="335.60" shape="2442.80,1.60 2107.20,1.60"/>
    </edge>
    <edge id="H0H1" from="H0" to="H1" priority="-1">
        <lane id="H0H1_0" index="0" speed="13.89" length="335.60" shape="2451.60,7.20 2451.60,342.80"/>
    </edge>
    <edge id="H0I0" from="H0" to="I0" priority="-1">
        <lane id="H0I0_0" index="0" speed="13.89" length="335.60" shape="2457.20,-1.60 2792.80,-1.60"/>
    </edge>
    <edge id="H1G1" from="H1" to="G1" priority="-1">
        <lane id="H1G1_0" index="0" speed="13.89" length="335.60" shape="2442.80,351.60 2107.20,351.60"/>
    </edge>
    <edge id="H1H0" from="H1" to="H0" priority="-1">
        <lane id="H1H0_0" index="0" speed="13.89" length="335.60" shape="2448.40,342.80 2448.40,7.20"/>
    </edge>
    <edge id="H1H2" from="H1" to="H2" priority="-1">
        <lane id="H1H2_0" index="0" speed="13.89" length="335.60" shape="2451.60,357.20 2451.60,692.80"/>
    </edge>
    <edge id="H1I1" from="H1" to="I1" priority="-1">
        <lane id="H1I1_0" index="0" speed="13.89" length="335.60" shape="2457.20,348.40 2792.80,348.40"/>
    </edge>
    <edge id="H2G2" from="H2" to="G2" priority="-1">
        <lane id="H2G2_0" index="0" speed="13.89" length="335.60" shape="2442.80,701.60 2107.20,701.60"/>
    </edge>
    <edge id="H2H1" from="H2" to="H1" priority="-1">
        <lane id="H2H1_0" index="0" speed="13.89" length="335.60" shape="2448.40,692.80 2448.40,357.20"/>
    </edge>
    <edge id="H2H3" from="H2" to="H3" priority="-1">
        <lane id="H2H3_0" index="0" speed="13.89" length="335.60" shape="2451.60,707.20 2451.60,1042.80"/>
    </edge>
    <edge id="H2I2" from="H2" to="I2" priority="-1">
        <lane id="H2I2_0" index="0" speed="13.89" length="335.60" shape="2457.20,698.40 2792.80,698.40"/>
    </edge>
    <edge id="H3G3" from="H3" to="G3" priority="-1">
        <lane id="H3G3_0" index="0" speed="13.89" length="335.60" shape="2442.80,1051.60 2107.20,1051.60"/>
    </edge>
    <edge id="H3H2" from="H3" to="H2" priority="-1">
        <lane id="H3H2_0" index="0" speed="13.89" length="335.60" shape="2448.40,1042.80 2448.40,707.20"/>
    </edge>
    <edge id="H3H4" from="H3" to="H4" priority="-1">
        <lane id="H3H4_0" index="0" speed="13.89" length="335.60" shape="2451.60,1057.20 2451.60,1392.80"/>
    </edge>
    <edge id="H3I3" from="H3" to="I3" priority="-1">
        <lane id="H3I3_0" index="0" speed="13.89" length="335.60" shape="2457.20,1048.40 2792.80,1048.40"/>
    </edge>
    <edge id="H4G4" from="H4" to="G4" priority="-1">
        <lane id="H4G4_0" index="0" speed="13.89" length="335.60" shape="2442.80,1401.60 2107.20,1401.60"/>
    </edge>
    <edge id="H4H3" from="H4" to="H3" priority="-1">
        <lane id="H4H3_0" index="0" speed="13.89" length="335.60" shape="2448.40,1392.80 2448.40,1057.20"/>
    </edge>
    <edge id="H4H5" from="H4" to="H5" priority="-1">
        <lane id="H4H5_0" index="0" speed="13.89" length="335.60" shape="2451.60,1407.20 2451.60,1742.80"/>
    </edge>
    <edge id="H4I4" from="H4" to="I4" priority="-1">
        <lane id="H4I4_0" index="0" speed="13.89" length="335.60" shape="2457.20,1398.40 2792.80,1398.40"/>
    </edge>
    <edge id="H5G5" from="H5" to="G5" priority="-1">
        <lane id="H5G5_0" index="0" speed="13.89" length="335.60" shape="2442.80,1751.60 2107.20,1751.60"/>
    </edge>
    <edge id="H5H4" from="H5" to="H4" priority="-1">
        <lane id="H5H4_0" index="0" speed="13.89" length="335.60" shape="2448.40,1742.80 2448.40,1407.20"/>
    </edge>
    <edge id="H5H6" from="H5" to="H6" priority="-1">
        <lane id="H5H6_0" index="0" speed="13.89" length="335.60" shape="2451.60,1757.20 2451.60,2092.80"/>
    </edge>
    <edge id="H5I5" from="H5" to="I5" priority="-1">
        <lane id="H5I5_0" index="0" speed="13.89" length="335.60" shape="2457.20,1748.40 2792.80,1748.40"/>
    </edge>
    <edge id="H6G6" from="H6" to="G6" priority="-1">
        <lane id="H6G6_0" index="0" speed="13.89" length="335.60" shape="2442.80,2101.60 2107.20,2101.60"/>
    </edge>
    <edge id="H6H5" from="H6" to="H5" priority="-1">
        <lane id="H6H5_0" index="0" speed="13.89" length="335.60" shape="2448.40,2092.80 2448.40,1757.20"/>
    </edge>
    <edge id="H6H7" from="H6" to="H7" priority="-1">
        <lane id="H6H7_0" index="0" speed="13.89" length="335.60" shape="2451.60,2107.20 2451.60,2442.80"/>
    </edge>
    <edge id="H6I6" from="H6" to="I6" priority="-1">
        <lane id="H6I6_0" index="0" speed="13.89" length="335.60" shape="2457.20,2098.40 2792.80,2098.40"/>
    </edge>
    <edge id="H7G7" from="H7" to="G7" priority="-1">
        <lane id="H7G7_0" index="0" speed="13.89" length="335.60" shape="2442.80,2451.60 2107.20,2451.60"/>
    </edge>
    <edge id="H7H6" from="H7" to="H6" priority="-1">
        <lane id="H7H6_0" index="0" speed="13.89" length="335.60" shape="2448.40,2442.80 2448.40,2107.20"/>
    </edge>
    <edge id="H7H8" from="H7" to="H8" priority="-1">
        <lane id="H7H8_0" index="0" speed="13.89" length="335.60" shape="2451.60,2457.20 2451.60,2792.80"/>
    </edge>
    <edge id="H7I7" from="H7" to="I7" priority="-1">
        <lane id="H7I7_0" index="0" speed="13.89" length="335.60" shape="2457.20,2448.40 2792.80,2448.40"/>
    </edge>
    <edge id="H8G8" from="H8" to="G8" priority="-1">
        <lane id="H8G8_0" index="0" speed="13.89" length="335.60" shape="2442.80,2801.60 2107.20,2801.60"/>
    </edge>
    <edge id="H8H7" from="H8" to="H7" priority="-1">
        <lane id="H8H7_0" index="0" speed="13.89" length="335.60" shape="2448.40,2792.80 2448.40,2457.20"/>
    </edge>
    <edge id="H8H9" from="H8" to="H9" priority="-1">
        <lane id="H8H9_0" index="0" speed="13.89" length="335.60" shape="2451.60,2807.20 2451.60,3142.80"/>
    </edge>
    <edge id="H8I8" from="H8" to="I8" priority="-1">
        <lane id="H8I8_0" index="0" speed="13.89" length="335.60" shape="2457.20,2798.40 2792.80,2798.40"/>
    </edge>
    <edge id="H9G9" from="H9" to="G9" priority="-1">
        <lane id="H9G9_0" index="0" speed="13.89" length="335.60" shape="2442.80,3151.60 2107.20,3151.60"/>
    </edge>
    <edge id="H9H8" from="H9" to="H8" priority="-1">
        <lane id="H9H8_0" index="0" speed="13.89" length="335.60" shape="2448.40,3142.80 2448.40,2807.20"/>
    </edge>
    <edge id="H9I9" from="H9" to="I9" priority="-1">
        <lane id="H9I9_0" index="0" speed="13.89" length="335.60" shape="2457.20,3148.40 2792.80,3148.40"/>
    </edge>
    <edge id="I0H0" from="I0" to="H0" priority="-1">
        <lane id="I0H0_0" index="0" speed="13.89" length="335.60" shape="2792.80,1.60 2457.20,1.60"/>
    </edge>
    <edge id="I0I1" from="I0" to="I1" priority="-1">
        <lane id="I0I1_0" index="0" speed="13.89" length="335.60" shape="2801.60,7.20 2801.60,342.80"/>
    </edge>
    <edge id="I0J0" from="I0" to="J0" priority="-1">
        <lane id="I0J0_0" index="0" speed="13.89" length="339.60" shape="2807.20,-1.60 3146.80,-1.60"/>
    </edge>
    <edge id="I1H1" from="I1" to="H1" priority="-1">
        <lane id="I1H1_0" index="0" speed="13.89" length="335.60" shape="2792.80,351.60 2457.20,351.60"/>
    </edge>
    <edge id="I1I0" from="I1" to="I0" priority="-1">
        <lane id="I1I0_0" index="0" speed="13.89" length="335.60" shape="2798.40,342.80 2798.40,7.20"/>
    </edge>
    <edge id="I1I2" from="I1" to="I2" priority="-1">
        <lane id="I1I2_0" index="0" speed="13.89" length="335.60" shape="2801.60,357.20 2801.60,692.80"/>
    </edge>
    <edge id="I1J1" from="I1" to="J1" priority="-1">
        <lane id="I1J1_0" index="0" speed="13.89" length="335.60" shape="2807.20,348.40 3142.80,348.40"/>
    </edge>
    <edge id="I2H2" from="I2" to="H2" priority="-1">
        <lane id="I2H2_0" index="0" speed="13.89" length="335.60" shape="2792.80,701.60 2457.20,701.60"/>
    </edge>
    <edge id="I2I1" from="I2" to="I1" priority="-1">
        <lane id="I2I1_0" index="0" speed="13.89" length="335.60" shape="2798.40,692.80 2798.40,357.20"/>
    </edge>
    <edge id="I2I3" from="I2" to="I3" priority="-1">
        <lane id="I2I3_0" index="0" speed="13.89" length="335.60" shape="2801.60,707.20 2801.60,1042.80"/>
    </edge>
    <edge id="I2J2" from="I2" to="J2" priority="-1">
        <lane id="I2J2_0" index="0" speed="13.89" length="335.60" shape="2807.20,698.40 3142.80,698.40"/>
    </edge>
    <edge id="I3H3" from="I3" to="H3" priority="-1">
        <lane id="I3H3_0" index="0" speed="13.89" length="335.60" shape="2792.80,1051.60 2457.20,1051.60"/>
    </edge>
    <edge id="I3I2" from="I3" to="I2" priority="-1">
        <lane id="I3I2_0" index="0" speed="13.89" length="335.60" shape="2798.40,1042.80 2798.40,707.20"/>
    </edge>
    <edge id="I3I4" from="I3" to="I4" priority="-1">
        <lane id="I3I4_0" index="0" speed="13.89" length="335.60" shape="2801.60,1057.20 2801.60,1392.80"/>
    </edge>
    <edge id="I3J3" from="I3" to="J3" priority="-1">
        <lane id="I3J3_0" index="0" speed="13.89" length="335.60" shape="2807.20,1048.40 3142.80,1048.40"/>
    </edge>
    <edge id="I4H4" from="I4" to="H4" priority="-1">
        <lane id="I4H4_0" index="0" speed="13.89" length="335.60" shape="2792.80,1401.60 2457.20,1401.60"/>
    </edge>
    <edge id="I4I3" from="I4" to="I3" priority="-1">
        <lane id="I4I3_0" index="0" speed="13.89" length="335.60" shape="2798.40,1392.80 2798.40,1057.20"/>
    </edge>
    <edge id="I4I5" from="I4" to="I5" priority="-1">
        <lane id="I4I5_0" index="0" speed="13.89" length="335.60" shape="2801.60,1407.20 2801.60,1742.80"/>
    </edge>
    <edge id="I4J4" from="I4" to="J4" priority="-1">
        <lane id="I4J4_0" index="0" speed="13.89" length="335.60" shape="2807.20,1398.40 3142.80,1398.40"/>
    </edge>
    <edge id="I5H5" from="I5" to="H5" priority="-1">
        <lane id="I5H5_0" index="0" speed="13.89" length="335.60" shape="2792.80,1751.60 2457.20,1751.60"/>
    </edge>
    <edge id="I5I4" from="I5" to="I4" priority="-1">
        <lane id="I5I4_0" index="0" speed="13.89" length="335.60" shape="2798.40,1742.80 2798.40,1407.20"/>
    </edge>
    <edge id="I5I6" from="I5" to="I6" priority="-1">
        <lane id="I5I6_0" index="0" speed="13.89" length="335.60" shape="2801.60,1757.20 2801.60,2092.80"/>
    </edge>
    <edge id="I5J5" from="I5" to="J5" priority="-1">
        <lane id="I5J5_0" index="0" speed="13.89" length="335.60" shape="2807.20,1748.40 3142.80,1748.40"/>
    </edge>
    <edge id="I6H6" from="I6" to="H6" priority="-1">
        <lane id="I6H6_0" index="0" speed="13.89" length="335.60" shape="2792.80,2101.60 2457.20,2101.60"/>
    </edge>
    <edge id="I6I5" from="I6" to="I5" priority="-1">
        <lane id="I6I5_0" index="0" speed="13.89" length="335.60" shape="2798.40,2092.80 2798.40,1757.20"/>
    </edge>
    <edge id="I6I7" from="I6" to="I7" priority="-1">
        <lane id="I6I7_0" index="0" speed="13.89" length="335.60" shape="2801.60,2107.20 2801.60,2442.80"/>
    </edge>
    <edge id="I6J6" from="I6" to="J6" priority="-1">
        <lane id="I6J6_0" index="0" speed="13.89" length="335.60" shape="2807.20,2098.40 3142.80,2098.40"/>
    </edge>
    <edge id="I7H7" from="I7" to="H7" priority="-1">
        <lane id="I7H7_0" index="0" speed="13.89" length="335.60" shape="2792.80,2451.60 2457.20,2451.60"/>
    </edge>
    <edge id="I7I6" from="I7" to="I6" priority="-1">
        <lane id="I7I6_0" index="0" speed="13.89" length="335.60" shape="2798.40,2442.80 2798.40,2107.20"/>
    </edge>
    <edge id="I7I8" from="I7" to="I8" priority="-1">
        <lane id="I7I8_0" index="0" speed="13.89" length="335.60" shape="2801.60,2457.20 2801.60,2792.80"/>
    </edge>
    <edge id="I7J7" from="I7" to="J7" priority="-1">
        <lane id="I7J7_0" index="0" speed="13.89" length="335.60" shape="2807.20,2448.40 3142.80,2448.40"/>
    </edge>
    <edge id="I8H8" from="I8" to="H8" priority="-1">
        <lane id="I8H8_0" index="0" speed="13.89" length="335.60" shape="2792.80,2801.60 2457.20,2801.60"/>
    </edge>
    <edge id="I8I7" from="I8" to="I7" priority="-1">
        <lane id="I8I7_0" index="0" speed="13.89" length="335.60" shape="2798.40,2792.80 2798.40,2457.20"/>
    </edge>
    <edge id="I8I9" from="I8" to="I9" priority="-1">
        <lane id="I8I9_0" index="0" speed="13.89" length="335.60" shape="2801.60,2807.20 2801.60,3142.80"/>
    </edge>
    <edge id="I8J8" from="I8" to="J8" priority="-1">
        <lane id="I8J8_0" index="0" speed="13.89" length="335.60" shape="2807.20,2798.40 3142.80,2798.40"/>
    </edge>
    <edge id="I9H9" from="I9" to="H9" priority="-1">
        <lane id="I9H9_0" index="0" speed="13.89" length="335.60" shape="2792.80,3151.60 2457.20,3151.60"/>
    </edge>
    <edge id="I9I8" from="I9" to="I8" priority="-1">
        <lane id="I9I8_0" index="0" speed="13.89" length="335.60" shape="2798.40,3142.80 2798.40,2807.20"/>
    </edge>
    <edge id="I9J9" from="I9" to="J9" priority="-1">
        <lane id="I9J9_0" index="0" speed="13.89" length="339.60" shape="2807.20,3148.40 3146.80,3148.40"/>
    </edge>
    <edge id="J0I0" from="J0" to="I0" priority="-1">
        <lane id="J0I0_0" index="0" speed="13.89" length="339.60" shape="3146.80,1.60 2807.20,1.60"/>
    </edge>
    <edge id="J0J1" from="J0" to="J1" priority="-1">
        <lane id="J0J1_0" index="0" speed="13.89" length="339.60" shape="3151.60,3.20 3151.60,342.80"/>
    </edge>
    <edge id="J1I1" from="J1" to="I1" priority="-1">
        <lane id="J1I1_0" index="0" speed="13.89" length="335.60" shape="3142.80,351.60 2807.20,351.60"/>
    </edge>
    <edge id="J1J0" from="J1" to="J0" priority="-1">
        <lane id="J1J0_0" index="0" speed="13.89" length="339.60" shape="3148.40,342.80 3148.40,3.20"/>
    </edge>
    <edge id="J1J2" from="J1" to="J2" priority="-1">
        <lane id="J1J2_0" index="0" speed="13.89" length="335.60" shape="3151.60,357.20 3151.60,692.80"/>
    </edge>
    <edge id="J2I2" from="J2" to="I2" priority="-1">
        <lane id="J2I2_0" index="0" speed="13.89" length="335.60" shape="3142.80,701.60 2807.20,701.60"/>
    </edge>
    <edge id="J2J1" from="J2" to="J1" priority="-1">
        <lane id="J2J1_0" index="0" speed="13.89" length="335.60" shape="3148.40,692.80 3148.40,357.20"/>
    </edge>
    <edge id="J2J3" from="J2" to="J3" priority="-1">
        <lane id="J2J3_0" index="0" speed="13.89" length="335.60" shape="3151.60,707.20 3151.60,1042.80"/>
    </edge>
    <edge id="J3I3" from="J3" to="I3" priority="-1">
        <lane id="J3I3_0" index="0" speed="13.89" length="335.60" shape="3142.80,1051.60 2807.20,1051.60"/>
    </edge>
    <edge id="J3J2" from="J3" to="J2" priority="-1">
        <lane id="J3J2_0" index="0" speed="13.89" length="335.60" shape="3148.40,1042.80 3148.40,707.20"/>
    </edge>
    <edge id="J3J4" from="J3" to="J4" priority="-1">
        <lane id="J3J4_0" index="0" speed="13.89" length="335.60" shape="3151.60,1057.20 3151.60,1392.80"/>
    </edge>
    <edge id="J4I4" from="J4" to="I4" priority="-1">
        <lane id="J4I4_0" index="0" speed="13.89" length="335.60" shape="3142.80,1401.60 2807.20,1401.60"/>
    </edge>
    <edge id="J4J3" from="J4" to="J3" priority="-1">
        <lane id="J4J3_0" index="0" speed="13.89" length="335.60" shape="3148.40,1392.80 3148.40,1057.20"/>
    </edge>
    <edge id="J4J5" from="J4" to="J5" priority="-1">
        <lane id="J4J5_0" index="0" speed="13.89" length="335.60" shape="3151.60,1407.20 3151.60,1742.80"/>
    </edge>
    <edge id="J5I5" from="J5" to="I5" priority="-1">
        <lane id="J5I5_0" index="0" speed="13.89" length="335.60" shape="3142.80,1751.60 2807.20,1751.60"/>
    </edge>
    <edge id="J5J4" from="J5" to="J4" priority="-1">
        <lane id="J5J4_0" index="0" speed="13.89" length="335.60" shape="3148.40,1742.80 3148.40,1407.20"/>
    </edge>
    <edge id="J5J6" from="J5" to="J6" priority="-1">
        <lane id="J5J6_0" index="0" speed="13.89" length="335.60" shape="3151.60,1757.20 3151.60,2092.80"/>
    </edge>
    <edge id="J6I6" from="J6" to="I6" priority="-1">
        <lane id="J6I6_0" index="0" speed="13.89" length="335.60" shape="3142.80,2101.60 2807.20,2101.60"/>
    </edge>
    <edge id="J6J5" from="J6" to="J5" priority="-1">
        <lane id="J6J5_0" index="0" speed="13.89" length="335.60" shape="3148.40,2092.80 3148.40,1757.20"/>
    </edge>
    <edge id="J6J7" from="J6" to="J7" priority="-1">
        <lane id="J6J7_0" index="0" speed="13.89" length="335.60" shape="3151.60,2107.20 3151.60,2442.80"/>
    </edge>
    <edge id="J7I7" from="J7" to="I7" priority="-1">
        <lane id="J7I7_0" index="0" speed="13.89" length="335.60" shape="3142.80,2451.60 2807.20,2451.60"/>
    </edge>
    <edge id="J7J6" from="J7" to="J6" priority="-1">
        <lane id="J7J6_0" index="0" speed="13.89" length="335.60" shape="3148.40,2442.80 3148.40,2107.20"/>
    </edge>
    <edge id="J7J8" from="J7" to="J8" priority="-1">
        <lane id="J7J8_0" index="0" speed="13.89" length="335.60" shape="3151.60,2457.20 3151.60,2792.80"/>
    </edge>
    <edge id="J8I8" from="J8" to="I8" priority="-1">
        <lane id="J8I8_0" index="0" speed="13.89" length="335.60" shape="3142.80,2801.60 2807.20,2801.60"/>
    </edge>
    <edge id="J8J7" from="J8" to="J7" priority="-1">
        <lane id="J8J7_0" index="0" speed="13.89" length="335.60" shape="3148.40,2792.80 3148.40,2457.20"/>
    </edge>
    <edge id="J8J9" from="J8" to="J9" priority="-1">
        <lane id="J8J9_0" index="0" speed="13.89" length="339.60" shape="3151.60,2807.20 3151.60,3146.80"/>
    </edge>
    <edge id="J9I9" from="J9" to="I9" priority="-1">
        <lane id="J9I9_0" index="0" speed="13.89" length="339.60" shape="3146.80,3151.60 2807.20,3151.60"/>
    </edge>
    <edge id="J9J8" from="J9" to="J8" priority="-1">
        <lane id="J9J8_0" index="0" speed="13.89" length="339.60" shape="3148.40,3146.80 3148.40,2807.20"/>
    </edge>

    <tlLogic id="A0" type="actuated" programID="0" offset="0">
        <phase duration="90" state="GG" minDur="10" maxDur="100"/>
    </tlLogic>
    <tlLogic id="A1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="A2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="A3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="A4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="A5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="A6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="A7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="A8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="A9" type="actuated" programID="0" offset="0">
        <phase duration="90" state="GG" minDur="10" maxDur="100"/>
    </tlLogic>
    <tlLogic id="B0" type="actuated" programID="0" offset="0">
        <phase duration="42" state="rrGGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B9" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="C0" type="actuated" programID="0" offset="0">
        <phase duration="42" state="rrGGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C9" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="D0" type="actuated" programID="0" offset="0">
        <phase duration="42" state="rrGGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D9" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="E0" type="actuated" programID="0" offset="0">
        <phase duration="42" state="rrGGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="E1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E9" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="F0" type="actuated" programID="0" offset="0">
        <phase duration="42" state="rrGGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="F1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="F2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="F3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="F4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="F5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="F6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="F7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="F8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="F9" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="G0" type="actuated" programID="0" offset="0">
        <phase duration="42" state="rrGGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="G1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="G2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="G3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="G4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="G5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="G6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="G7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="G8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="G9" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="H0" type="actuated" programID="0" offset="0">
        <phase duration="42" state="rrGGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="H1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="H2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="H3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="H4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="H5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="H6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="H7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="H8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="H9" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="I0" type="actuated" programID="0" offset="0">
        <phase duration="42" state="rrGGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrGyyy"/>
        <phase duration="42" state="GGGrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyGrrr"/>
    </tlLogic>
    <tlLogic id="I1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="I2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="I3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="I4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="I5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="I6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="I7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="I8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="I9" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GgrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrrGy"/>
        <phase duration="42" state="rrGGGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyGr"/>
    </tlLogic>
    <tlLogic id="J0" type="actuated" programID="0" offset="0">
        <phase duration="90" state="GG" minDur="10" maxDur="100"/>
    </tlLogic>
    <tlLogic id="J1" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGGgrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="J2" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGGgrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="J3" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGGgrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="J4" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGGgrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="J5" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGGgrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="J6" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGGgrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="J7" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGGgrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="J8" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGGgrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Gyyyrr"/>
        <phase duration="42" state="GrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="Grrryy"/>
    </tlLogic>
    <tlLogic id="J9" type="actuated" programID="0" offset="0">
        <phase duration="90" state="GG" minDur="10" maxDur="100"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="0.00" y="0.00" incLanes="A1A0_0 B0A0_0" intLanes=":A0_0_0 :A0_1_0" shape="-3.20,3.20 3.20,3.20 3.20,-3.20 -0.36,-2.49 -1.60,-1.60 -2.49,-0.36 -3.02,1.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="0.00" y="350.00" incLanes="A2A1_0 B1A1_0 A0A1_0" intLanes=":A1_0_0 :A1_6_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0" shape="-3.20,357.20 3.20,357.20 3.64,354.98 4.20,354.20 4.98,353.64 5.98,353.31 7.20,353.20 7.20,346.80 4.98,346.36 4.20,345.80 3.64,345.02 3.31,344.02 3.20,342.80 -3.20,342.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="0.00" y="700.00" incLanes="A3A2_0 B2A2_0 A1A2_0" intLanes=":A2_0_0 :A2_6_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_5_0" shape="-3.20,707.20 3.20,707.20 3.64,704.98 4.20,704.20 4.98,703.64 5.98,703.31 7.20,703.20 7.20,696.80 4.98,696.36 4.20,695.80 3.64,695.02 3.31,694.02 3.20,692.80 -3.20,692.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="0.00" y="1050.00" incLanes="A4A3_0 B3A3_0 A2A3_0" intLanes=":A3_0_0 :A3_6_0 :A3_2_0 :A3_3_0 :A3_4_0 :A3_5_0" shape="-3.20,1057.20 3.20,1057.20 3.64,1054.98 4.20,1054.20 4.98,1053.64 5.98,1053.31 7.20,1053.20 7.20,1046.80 4.98,1046.36 4.20,1045.80 3.64,1045.02 3.31,1044.02 3.20,1042.80 -3.20,1042.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A4" type="traffic_light" x="0.00" y="1400.00" incLanes="A5A4_0 B4A4_0 A3A4_0" intLanes=":A4_0_0 :A4_6_0 :A4_2_0 :A4_3_0 :A4_4_0 :A4_5_0" shape="-3.20,1407.20 3.20,1407.20 3.64,1404.98 4.20,1404.20 4.98,1403.64 5.98,1403.31 7.20,1403.20 7.20,1396.80 4.98,1396.36 4.20,1395.80 3.64,1395.02 3.31,1394.02 3.20,1392.80 -3.20,1392.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A5" type="traffic_light" x="0.00" y="1750.00" incLanes="A6A5_0 B5A5_0 A4A5_0" intLanes=":A5_0_0 :A5_6_0 :A5_2_0 :A5_3_0 :A5_4_0 :A5_5_0" shape="-3.20,1757.20 3.20,1757.20 3.64,1754.98 4.20,1754.20 4.98,1753.64 5.98,1753.31 7.20,1753.20 7.20,1746.80 4.98,1746.36 4.20,1745.80 3.64,1745.02 3.31,1744.02 3.20,1742.80 -3.20,1742.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A6" type="traffic_light" x="0.00" y="2100.00" incLanes="A7A6_0 B6A6_0 A5A6_0" intLanes=":A6_0_0 :A6_6_0 :A6_2_0 :A6_3_0 :A6_4_0 :A6_5_0" shape="-3.20,2107.20 3.20,2107.20 3.64,2104.98 4.20,2104.20 4.98,2103.64 5.98,2103.31 7.20,2103.20 7.20,2096.80 4.98,2096.36 4.20,2095.80 3.64,2095.02 3.31,2094.02 3.20,2092.80 -3.20,2092.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A7" type="traffic_light" x="0.00" y="2450.00" incLanes="A8A7_0 B7A7_0 A6A7_0" intLanes=":A7_0_0 :A7_6_0 :A7_2_0 :A7_3_0 :A7_4_0 :A7_5_0" shape="-3.20,2457.20 3.20,2457.20 3.64,2454.98 4.20,2454.20 4.98,2453.64 5.98,2453.31 7.20,2453.20 7.20,2446.80 4.98,2446.36 4.20,2445.80 3.64,2445.02 3.31,2444.02 3.20,2442.80 -3.20,2442.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A8" type="traffic_light" x="0.00" y="2800.00" incLanes="A9A8_0 B8A8_0 A7A8_0" intLanes=":A8_0_0 :A8_6_0 :A8_2_0 :A8_3_0 :A8_4_0 :A8_5_0" shape="-3.20,2807.20 3.20,2807.20 3.64,2804.98 4.20,2804.20 4.98,2803.64 5.98,2803.31 7.20,2803.20 7.20,2796.80 4.98,2796.36 4.20,2795.80 3.64,2795.02 3.31,2794.02 3.20,2792.80 -3.20,2792.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="A9" type="traffic_light" x="0.00" y="3150.00" incLanes="B9A9_0 A8A9_0" intLanes=":A9_0_0 :A9_1_0" shape="3.20,3153.20 3.20,3146.80 -3.20,3146.80 -2.49,3150.36 -1.60,3151.60 -0.36,3152.49 1.24,3153.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="350.00" y="0.00" incLanes="B1B0_0 C0B0_0 A0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_6_0" shape="346.80,7.20 353.20,7.20 353.64,4.98 354.20,4.20 354.98,3.64 355.98,3.31 357.20,3.20 357.20,-3.20 342.80,-3.20 342.80,3.20 345.02,3.64 345.80,4.20 346.36,4.98 346.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="350.00" y="350.00" incLanes="B2B1_0 C1B1_0 B0B1_0 A1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_12_0 :B1_3_0 :B1_4_0 :B1_13_0 :B1_6_0 :B1_7_0 :B1_14_0 :B1_9_0 :B1_10_0 :B1_15_0" shape="346.80,357.20 353.20,357.20 353.64,354.98 354.20,354.20 354.98,353.64 355.98,353.31 357.20,353.20 357.20,346.80 354.98,346.36 354.20,345.80 353.64,345.02 353.31,344.02 353.20,342.80 346.80,342.80 346.36,345.02 345.80,345.80 345.02,346.36 344.02,346.69 342.80,346.80 342.80,353.20 345.02,353.64 345.80,354.20 346.36,354.98 346.69,355.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="350.00" y="700.00" incLanes="B3B2_0 C2B2_0 B1B2_0 A2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_12_0 :B2_3_0 :B2_4_0 :B2_13_0 :B2_6_0 :B2_7_0 :B2_14_0 :B2_9_0 :B2_10_0 :B2_15_0" shape="346.80,707.20 353.20,707.20 353.64,704.98 354.20,704.20 354.98,703.64 355.98,703.31 357.20,703.20 357.20,696.80 354.98,696.36 354.20,695.80 353.64,695.02 353.31,694.02 353.20,692.80 346.80,692.80 346.36,695.02 345.80,695.80 345.02,696.36 344.02,696.69 342.80,696.80 342.80,703.20 345.02,703.64 345.80,704.20 346.36,704.98 346.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="350.00" y="1050.00" incLanes="B4B3_0 C3B3_0 B2B3_0 A3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_12_0 :B3_3_0 :B3_4_0 :B3_13_0 :B3_6_0 :B3_7_0 :B3_14_0 :B3_9_0 :B3_10_0 :B3_15_0" shape="346.80,1057.20 353.20,1057.20 353.64,1054.98 354.20,1054.20 354.98,1053.64 355.98,1053.31 357.20,1053.20 357.20,1046.80 354.98,1046.36 354.20,1045.80 353.64,1045.02 353.31,1044.02 353.20,1042.80 346.80,1042.80 346.36,1045.02 345.80,1045.80 345.02,1046.36 344.02,1046.69 342.80,1046.80 342.80,1053.20 345.02,1053.64 345.80,1054.20 346.36,1054.98 346.69,1055.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="350.00" y="1400.00" incLanes="B5B4_0 C4B4_0 B3B4_0 A4B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_12_0 :B4_3_0 :B4_4_0 :B4_13_0 :B4_6_0 :B4_7_0 :B4_14_0 :B4_9_0 :B4_10_0 :B4_15_0" shape="346.80,1407.20 353.20,1407.20 353.64,1404.98 354.20,1404.20 354.98,1403.64 355.98,1403.31 357.20,1403.20 357.20,1396.80 354.98,1396.36 354.20,1395.80 353.64,1395.02 353.31,1394.02 353.20,1392.80 346.80,1392.80 346.36,1395.02 345.80,1395.80 345.02,1396.36 344.02,1396.69 342.80,1396.80 342.80,1403.20 345.02,1403.64 345.80,1404.20 346.36,1404.98 346.69,1405.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B5" type="traffic_light" x="350.00" y="1750.00" incLanes="B6B5_0 C5B5_0 B4B5_0 A5B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_12_0 :B5_3_0 :B5_4_0 :B5_13_0 :B5_6_0 :B5_7_0 :B5_14_0 :B5_9_0 :B5_10_0 :B5_15_0" shape="346.80,1757.20 353.20,1757.20 353.64,1754.98 354.20,1754.20 354.98,1753.64 355.98,1753.31 357.20,1753.20 357.20,1746.80 354.98,1746.36 354.20,1745.80 353.64,1745.02 353.31,1744.02 353.20,1742.80 346.80,1742.80 346.36,1745.02 345.80,1745.80 345.02,1746.36 344.02,1746.69 342.80,1746.80 342.80,1753.20 345.02,1753.64 345.80,1754.20 346.36,1754.98 346.69,1755.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B6" type="traffic_light" x="350.00" y="2100.00" incLanes="B7B6_0 C6B6_0 B5B6_0 A6B6_0" intLanes=":B6_0_0 :B6_1_0 :B6_12_0 :B6_3_0 :B6_4_0 :B6_13_0 :B6_6_0 :B6_7_0 :B6_14_0 :B6_9_0 :B6_10_0 :B6_15_0" shape="346.80,2107.20 353.20,2107.20 353.64,2104.98 354.20,2104.20 354.98,2103.64 355.98,2103.31 357.20,2103.20 357.20,2096.80 354.98,2096.36 354.20,2095.80 353.64,2095.02 353.31,2094.02 353.20,2092.80 346.80,2092.80 346.36,2095.02 345.80,2095.80 345.02,2096.36 344.02,2096.69 342.80,2096.80 342.80,2103.20 345.02,2103.64 345.80,2104.20 346.36,2104.98 346.69,2105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B7" type="traffic_light" x="350.00" y="2450.00" incLanes="B8B7_0 C7B7_0 B6B7_0 A7B7_0" intLanes=":B7_0_0 :B7_1_0 :B7_12_0 :B7_3_0 :B7_4_0 :B7_13_0 :B7_6_0 :B7_7_0 :B7_14_0 :B7_9_0 :B7_10_0 :B7_15_0" shape="346.80,2457.20 353.20,2457.20 353.64,2454.98 354.20,2454.20 354.98,2453.64 355.98,2453.31 357.20,2453.20 357.20,2446.80 354.98,2446.36 354.20,2445.80 353.64,2445.02 353.31,2444.02 353.20,2442.80 346.80,2442.80 346.36,2445.02 345.80,2445.80 345.02,2446.36 344.02,2446.69 342.80,2446.80 342.80,2453.20 345.02,2453.64 345.80,2454.20 346.36,2454.98 346.69,2455.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B8" type="traffic_light" x="350.00" y="2800.00" incLanes="B9B8_0 C8B8_0 B7B8_0 A8B8_0" intLanes=":B8_0_0 :B8_1_0 :B8_12_0 :B8_3_0 :B8_4_0 :B8_13_0 :B8_6_0 :B8_7_0 :B8_14_0 :B8_9_0 :B8_10_0 :B8_15_0" shape="346.80,2807.20 353.20,2807.20 353.64,2804.98 354.20,2804.20 354.98,2803.64 355.98,2803.31 357.20,2803.20 357.20,2796.80 354.98,2796.36 354.20,2795.80 353.64,2795.02 353.31,2794.02 353.20,2792.80 346.80,2792.80 346.36,2795.02 345.80,2795.80 345.02,2796.36 344.02,2796.69 342.80,2796.80 342.80,2803.20 345.02,2803.64 345.80,2804.20 346.36,2804.98 346.69,2805.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B9" type="traffic_light" x="350.00" y="3150.00" incLanes="C9B9_0 B8B9_0 A9B9_0" intLanes=":B9_0_0 :B9_6_0 :B9_2_0 :B9_3_0 :B9_4_0 :B9_5_0" shape="357.20,3153.20 357.20,3146.80 354.98,3146.36 354.20,3145.80 353.64,3145.02 353.31,3144.02 353.20,3142.80 346.80,3142.80 346.36,3145.02 345.80,3145.80 345.02,3146.36 344.02,3146.69 342.80,3146.80 342.80,3153.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="700.00" y="0.00" incLanes="C1C0_0 D0C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_6_0" shape="696.80,7.20 703.20,7.20 703.64,4.98 704.20,4.20 704.98,3.64 705.98,3.31 707.20,3.20 707.20,-3.20 692.80,-3.20 692.80,3.20 695.02,3.64 695.80,4.20 696.36,4.98 696.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="700.00" y="350.00" incLanes="C2C1_0 D1C1_0 C0C1_0 B1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_12_0 :C1_3_0 :C1_4_0 :C1_13_0 :C1_6_0 :C1_7_0 :C1_14_0 :C1_9_0 :C1_10_0 :C1_15_0" shape="696.80,357.20 703.20,357.20 703.64,354.98 704.20,354.20 704.98,353.64 705.98,353.31 707.20,353.20 707.20,346.80 704.98,346.36 704.20,345.80 703.64,345.02 703.31,344.02 703.20,342.80 696.80,342.80 696.36,345.02 695.80,345.80 695.02,346.36 694.02,346.69 692.80,346.80 692.80,353.20 695.02,353.64 695.80,354.20 696.36,354.98 696.69,355.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="700.00" y="700.00" incLanes="C3C2_0 D2C2_0 C1C2_0 B2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_12_0 :C2_3_0 :C2_4_0 :C2_13_0 :C2_6_0 :C2_7_0 :C2_14_0 :C2_9_0 :C2_10_0 :C2_15_0" shape="696.80,707.20 703.20,707.20 703.64,704.98 704.20,704.20 704.98,703.64 705.98,703.31 707.20,703.20 707.20,696.80 704.98,696.36 704.20,695.80 703.64,695.02 703.31,694.02 703.20,692.80 696.80,692.80 696.36,695.02 695.80,695.80 695.02,696.36 694.02,696.69 692.80,696.80 692.80,703.20 695.02,703.64 695.80,704.20 696.36,704.98 696.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="700.00" y="1050.00" incLanes="C4C3_0 D3C3_0 C2C3_0 B3C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_12_0 :C3_3_0 :C3_4_0 :C3_13_0 :C3_6_0 :C3_7_0 :C3_14_0 :C3_9_0 :C3_10_0 :C3_15_0" shape="696.80,1057.20 703.20,1057.20 703.64,1054.98 704.20,1054.20 704.98,1053.64 705.98,1053.31 707.20,1053.20 707.20,1046.80 704.98,1046.36 704.20,1045.80 703.64,1045.02 703.31,1044.02 703.20,1042.80 696.80,1042.80 696.36,1045.02 695.80,1045.80 695.02,1046.36 694.02,1046.69 692.80,1046.80 692.80,1053.20 695.02,1053.64 695.80,1054.20 696.36,1054.98 696.69,1055.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="700.00" y="1400.00" incLanes="C5C4_0 D4C4_0 C3C4_0 B4C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_12_0 :C4_3_0 :C4_4_0 :C4_13_0 :C4_6_0 :C4_7_0 :C4_14_0 :C4_9_0 :C4_10_0 :C4_15_0" shape="696.80,1407.20 703.20,1407.20 703.64,1404.98 704.20,1404.20 704.98,1403.64 705.98,1403.31 707.20,1403.20 707.20,1396.80 704.98,1396.36 704.20,1395.80 703.64,1395.02 703.31,1394.02 703.20,1392.80 696.80,1392.80 696.36,1395.02 695.80,1395.80 695.02,1396.36 694.02,1396.69 692.80,1396.80 692.80,1403.20 695.02,1403.64 695.80,1404.20 696.36,1404.98 696.69,1405.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C5" type="traffic_light" x="700.00" y="1750.00" incLanes="C6C5_0 D5C5_0 C4C5_0 B5C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_12_0 :C5_3_0 :C5_4_0 :C5_13_0 :C5_6_0 :C5_7_0 :C5_14_0 :C5_9_0 :C5_10_0 :C5_15_0" shape="696.80,1757.20 703.20,1757.20 703.64,1754.98 704.20,1754.20 704.98,1753.64 705.98,1753.31 707.20,1753.20 707.20,1746.80 704.98,1746.36 704.20,1745.80 703.64,1745.02 703.31,1744.02 703.20,1742.80 696.80,1742.80 696.36,1745.02 695.80,1745.80 695.02,1746.36 694.02,1746.69 692.80,1746.80 692.80,1753.20 695.02,1753.64 695.80,1754.20 696.36,1754.98 696.69,1755.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C6" type="traffic_light" x="700.00" y="2100.00" incLanes="C7C6_0 D6C6_0 C5C6_0 B6C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_12_0 :C6_3_0 :C6_4_0 :C6_13_0 :C6_6_0 :C6_7_0 :C6_14_0 :C6_9_0 :C6_10_0 :C6_15_0" shape="696.80,2107.20 703.20,2107.20 703.64,2104.98 704.20,2104.20 704.98,2103.64 705.98,2103.31 707.20,2103.20 707.20,2096.80 704.98,2096.36 704.20,2095.80 703.64,2095.02 703.31,2094.02 703.20,2092.80 696.80,2092.80 696.36,2095.02 695.80,2095.80 695.02,2096.36 694.02,2096.69 692.80,2096.80 692.80,2103.20 695.02,2103.64 695.80,2104.20 696.36,2104.98 696.69,2105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C7" type="traffic_light" x="700.00" y="2450.00" incLanes="C8C7_0 D7C7_0 C6C7_0 B7C7_0" intLanes=":C7_0_0 :C7_1_0 :C7_12_0 :C7_3_0 :C7_4_0 :C7_13_0 :C7_6_0 :C7_7_0 :C7_14_0 :C7_9_0 :C7_10_0 :C7_15_0" shape="696.80,2457.20 703.20,2457.20 703.64,2454.98 704.20,2454.20 704.98,2453.64 705.98,2453.31 707.20,2453.20 707.20,2446.80 704.98,2446.36 704.20,2445.80 703.64,2445.02 703.31,2444.02 703.20,2442.80 696.80,2442.80 696.36,2445.02 695.80,2445.80 695.02,2446.36 694.02,2446.69 692.80,2446.80 692.80,2453.20 695.02,2453.64 695.80,2454.20 696.36,2454.98 696.69,2455.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C8" type="traffic_light" x="700.00" y="2800.00" incLanes="C9C8_0 D8C8_0 C7C8_0 B8C8_0" intLanes=":C8_0_0 :C8_1_0 :C8_12_0 :C8_3_0 :C8_4_0 :C8_13_0 :C8_6_0 :C8_7_0 :C8_14_0 :C8_9_0 :C8_10_0 :C8_15_0" shape="696.80,2807.20 703.20,2807.20 703.64,2804.98 704.20,2804.20 704.98,2803.64 705.98,2803.31 707.20,2803.20 707.20,2796.80 704.98,2796.36 704.20,2795.80 703.64,2795.02 703.31,2794.02 703.20,2792.80 696.80,2792.80 696.36,2795.02 695.80,2795.80 695.02,2796.36 694.02,2796.69 692.80,2796.80 692.80,2803.20 695.02,2803.64 695.80,2804.20 696.36,2804.98 696.69,2805.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C9" type="traffic_light" x="700.00" y="3150.00" incLanes="D9C9_0 C8C9_0 B9C9_0" intLanes=":C9_0_0 :C9_6_0 :C9_2_0 :C9_3_0 :C9_4_0 :C9_5_0" shape="707.20,3153.20 707.20,3146.80 704.98,3146.36 704.20,3145.80 703.64,3145.02 703.31,3144.02 703.20,3142.80 696.80,3142.80 696.36,3145.02 695.80,3145.80 695.02,3146.36 694.02,3146.69 692.80,3146.80 692.80,3153.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="1050.00" y="0.00" incLanes="D1D0_0 E0D0_0 C0D0_0" intLanes=":D0_0_0 :D0_1_0 :D0_2_0 :D0_3_0 :D0_4_0 :D0_6_0" shape="1046.80,7.20 1053.20,7.20 1053.64,4.98 1054.20,4.20 1054.98,3.64 1055.98,3.31 1057.20,3.20 1057.20,-3.20 1042.80,-3.20 1042.80,3.20 1045.02,3.64 1045.80,4.20 1046.36,4.98 1046.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="1050.00" y="350.00" incLanes="D2D1_0 E1D1_0 D0D1_0 C1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_12_0 :D1_3_0 :D1_4_0 :D1_13_0 :D1_6_0 :D1_7_0 :D1_14_0 :D1_9_0 :D1_10_0 :D1_15_0" shape="1046.80,357.20 1053.20,357.20 1053.64,354.98 1054.20,354.20 1054.98,353.64 1055.98,353.31 1057.20,353.20 1057.20,346.80 1054.98,346.36 1054.20,345.80 1053.64,345.02 1053.31,344.02 1053.20,342.80 1046.80,342.80 1046.36,345.02 1045.80,345.80 1045.02,346.36 1044.02,346.69 1042.80,346.80 1042.80,353.20 1045.02,353.64 1045.80,354.20 1046.36,354.98 1046.69,355.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="1050.00" y="700.00" incLanes="D3D2_0 E2D2_0 D1D2_0 C2D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_12_0 :D2_3_0 :D2_4_0 :D2_13_0 :D2_6_0 :D2_7_0 :D2_14_0 :D2_9_0 :D2_10_0 :D2_15_0" shape="1046.80,707.20 1053.20,707.20 1053.64,704.98 1054.20,704.20 1054.98,703.64 1055.98,703.31 1057.20,703.20 1057.20,696.80 1054.98,696.36 1054.20,695.80 1053.64,695.02 1053.31,694.02 1053.20,692.80 1046.80,692.80 1046.36,695.02 1045.80,695.80 1045.02,696.36 1044.02,696.69 1042.80,696.80 1042.80,703.20 1045.02,703.64 1045.80,704.20 1046.36,704.98 1046.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="1050.00" y="1050.00" incLanes="D4D3_0 E3D3_0 D2D3_0 C3D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_12_0 :D3_3_0 :D3_4_0 :D3_13_0 :D3_6_0 :D3_7_0 :D3_14_0 :D3_9_0 :D3_10_0 :D3_15_0" shape="1046.80,1057.20 1053.20,1057.20 1053.64,1054.98 1054.20,1054.20 1054.98,1053.64 1055.98,1053.31 1057.20,1053.20 1057.20,1046.80 1054.98,1046.36 1054.20,1045.80 1053.64,1045.02 1053.31,1044.02 1053.20,1042.80 1046.80,1042.80 1046.36,1045.02 1045.80,1045.80 1045.02,1046.36 1044.02,1046.69 1042.80,1046.80 1042.80,1053.20 1045.02,1053.64 1045.80,1054.20 1046.36,1054.98 1046.69,1055.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D4" type="traffic_light" x="1050.00" y="1400.00" incLanes="D5D4_0 E4D4_0 D3D4_0 C4D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_12_0 :D4_3_0 :D4_4_0 :D4_13_0 :D4_6_0 :D4_7_0 :D4_14_0 :D4_9_0 :D4_10_0 :D4_15_0" shape="1046.80,1407.20 1053.20,1407.20 1053.64,1404.98 1054.20,1404.20 1054.98,1403.64 1055.98,1403.31 1057.20,1403.20 1057.20,1396.80 1054.98,1396.36 1054.20,1395.80 1053.64,1395.02 1053.31,1394.02 1053.20,1392.80 1046.80,1392.80 1046.36,1395.02 1045.80,1395.80 1045.02,1396.36 1044.02,1396.69 1042.80,1396.80 1042.80,1403.20 1045.02,1403.64 1045.80,1404.20 1046.36,1404.98 1046.69,1405.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D5" type="traffic_light" x="1050.00" y="1750.00" incLanes="D6D5_0 E5D5_0 D4D5_0 C5D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_12_0 :D5_3_0 :D5_4_0 :D5_13_0 :D5_6_0 :D5_7_0 :D5_14_0 :D5_9_0 :D5_10_0 :D5_15_0" shape="1046.80,1757.20 1053.20,1757.20 1053.64,1754.98 1054.20,1754.20 1054.98,1753.64 1055.98,1753.31 1057.20,1753.20 1057.20,1746.80 1054.98,1746.36 1054.20,1745.80 1053.64,1745.02 1053.31,1744.02 1053.20,1742.80 1046.80,1742.80 1046.36,1745.02 1045.80,1745.80 1045.02,1746.36 1044.02,1746.69 1042.80,1746.80 1042.80,1753.20 1045.02,1753.64 1045.80,1754.20 1046.36,1754.98 1046.69,1755.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D6" type="traffic_light" x="1050.00" y="2100.00" incLanes="D7D6_0 E6D6_0 D5D6_0 C6D6_0" intLanes=":D6_0_0 :D6_1_0 :D6_12_0 :D6_3_0 :D6_4_0 :D6_13_0 :D6_6_0 :D6_7_0 :D6_14_0 :D6_9_0 :D6_10_0 :D6_15_0" shape="1046.80,2107.20 1053.20,2107.20 1053.64,2104.98 1054.20,2104.20 1054.98,2103.64 1055.98,2103.31 1057.20,2103.20 1057.20,2096.80 1054.98,2096.36 1054.20,2095.80 1053.64,2095.02 1053.31,2094.02 1053.20,2092.80 1046.80,2092.80 1046.36,2095.02 1045.80,2095.80 1045.02,2096.36 1044.02,2096.69 1042.80,2096.80 1042.80,2103.20 1045.02,2103.64 1045.80,2104.20 1046.36,2104.98 1046.69,2105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D7" type="traffic_light" x="1050.00" y="2450.00" incLanes="D8D7_0 E7D7_0 D6D7_0 C7D7_0" intLanes=":D7_0_0 :D7_1_0 :D7_12_0 :D7_3_0 :D7_4_0 :D7_13_0 :D7_6_0 :D7_7_0 :D7_14_0 :D7_9_0 :D7_10_0 :D7_15_0" shape="1046.80,2457.20 1053.20,2457.20 1053.64,2454.98 1054.20,2454.20 1054.98,2453.64 1055.98,2453.31 1057.20,2453.20 1057.20,2446.80 1054.98,2446.36 1054.20,2445.80 1053.64,2445.02 1053.31,2444.02 1053.20,2442.80 1046.80,2442.80 1046.36,2445.02 1045.80,2445.80 1045.02,2446.36 1044.02,2446.69 1042.80,2446.80 1042.80,2453.20 1045.02,2453.64 1045.80,2454.20 1046.36,2454.98 1046.69,2455.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D8" type="traffic_light" x="1050.00" y="2800.00" incLanes="D9D8_0 E8D8_0 D7D8_0 C8D8_0" intLanes=":D8_0_0 :D8_1_0 :D8_12_0 :D8_3_0 :D8_4_0 :D8_13_0 :D8_6_0 :D8_7_0 :D8_14_0 :D8_9_0 :D8_10_0 :D8_15_0" shape="1046.80,2807.20 1053.20,2807.20 1053.64,2804.98 1054.20,2804.20 1054.98,2803.64 1055.98,2803.31 1057.20,2803.20 1057.20,2796.80 1054.98,2796.36 1054.20,2795.80 1053.64,2795.02 1053.31,2794.02 1053.20,2792.80 1046.80,2792.80 1046.36,2795.02 1045.80,2795.80 1045.02,2796.36 1044.02,2796.69 1042.80,2796.80 1042.80,2803.20 1045.02,2803.64 1045.80,2804.20 1046.36,2804.98 1046.69,2805.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D9" type="traffic_light" x="1050.00" y="3150.00" incLanes="E9D9_0 D8D9_0 C9D9_0" intLanes=":D9_0_0 :D9_6_0 :D9_2_0 :D9_3_0 :D9_4_0 :D9_5_0" shape="1057.20,3153.20 1057.20,3146.80 1054.98,3146.36 1054.20,3145.80 1053.64,3145.02 1053.31,3144.02 1053.20,3142.80 1046.80,3142.80 1046.36,3145.02 1045.80,3145.80 1045.02,3146.36 1044.02,3146.69 1042.80,3146.80 1042.80,3153.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="1400.00" y="0.00" incLanes="E1E0_0 F0E0_0 D0E0_0" intLanes=":E0_0_0 :E0_1_0 :E0_2_0 :E0_3_0 :E0_4_0 :E0_6_0" shape="1396.80,7.20 1403.20,7.20 1403.64,4.98 1404.20,4.20 1404.98,3.64 1405.98,3.31 1407.20,3.20 1407.20,-3.20 1392.80,-3.20 1392.80,3.20 1395.02,3.64 1395.80,4.20 1396.36,4.98 1396.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="E1" type="traffic_light" x="1400.00" y="350.00" incLanes="E2E1_0 F1E1_0 E0E1_0 D1E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_12_0 :E1_3_0 :E1_4_0 :E1_13_0 :E1_6_0 :E1_7_0 :E1_14_0 :E1_9_0 :E1_10_0 :E1_15_0" shape="1396.80,357.20 1403.20,357.20 1403.64,354.98 1404.20,354.20 1404.98,353.64 1405.98,353.31 1407.20,353.20 1407.20,346.80 1404.98,346.36 1404.20,345.80 1403.64,345.02 1403.31,344.02 1403.20,342.80 1396.80,342.80 1396.36,345.02 1395.80,345.80 1395.02,346.36 1394.02,346.69 1392.80,346.80 1392.80,353.20 1395.02,353.64 1395.80,354.20 1396.36,354.98 1396.69,355.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E2" type="traffic_light" x="1400.00" y="700.00" incLanes="E3E2_0 F2E2_0 E1E2_0 D2E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_12_0 :E2_3_0 :E2_4_0 :E2_13_0 :E2_6_0 :E2_7_0 :E2_14_0 :E2_9_0 :E2_10_0 :E2_15_0" shape="1396.80,707.20 1403.20,707.20 1403.64,704.98 1404.20,704.20 1404.98,703.64 1405.98,703.31 1407.20,703.20 1407.20,696.80 1404.98,696.36 1404.20,695.80 1403.64,695.02 1403.31,694.02 1403.20,692.80 1396.80,692.80 1396.36,695.02 1395.80,695.80 1395.02,696.36 1394.02,696.69 1392.80,696.80 1392.80,703.20 1395.02,703.64 1395.80,704.20 1396.36,704.98 1396.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E3" type="traffic_light" x="1400.00" y="1050.00" incLanes="E4E3_0 F3E3_0 E2E3_0 D3E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_12_0 :E3_3_0 :E3_4_0 :E3_13_0 :E3_6_0 :E3_7_0 :E3_14_0 :E3_9_0 :E3_10_0 :E3_15_0" shape="1396.80,1057.20 1403.20,1057.20 1403.64,1054.98 1404.20,1054.20 1404.98,1053.64 1405.98,1053.31 1407.20,1053.20 1407.20,1046.80 1404.98,1046.36 1404.20,1045.80 1403.64,1045.02 1403.31,1044.02 1403.20,1042.80 1396.80,1042.80 1396.36,1045.02 1395.80,1045.80 1395.02,1046.36 1394.02,1046.69 1392.80,1046.80 1392.80,1053.20 1395.02,1053.64 1395.80,1054.20 1396.36,1054.98 1396.69,1055.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E4" type="traffic_light" x="1400.00" y="1400.00" incLanes="E5E4_0 F4E4_0 E3E4_0 D4E4_0" intLanes=":E4_0_0 :E4_1_0 :E4_12_0 :E4_3_0 :E4_4_0 :E4_13_0 :E4_6_0 :E4_7_0 :E4_14_0 :E4_9_0 :E4_10_0 :E4_15_0" shape="1396.80,1407.20 1403.20,1407.20 1403.64,1404.98 1404.20,1404.20 1404.98,1403.64 1405.98,1403.31 1407.20,1403.20 1407.20,1396.80 1404.98,1396.36 1404.20,1395.80 1403.64,1395.02 1403.31,1394.02 1403.20,1392.80 1396.80,1392.80 1396.36,1395.02 1395.80,1395.80 1395.02,1396.36 1394.02,1396.69 1392.80,1396.80 1392.80,1403.20 1395.02,1403.64 1395.80,1404.20 1396.36,1404.98 1396.69,1405.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E5" type="traffic_light" x="1400.00" y="1750.00" incLanes="E6E5_0 F5E5_0 E4E5_0 D5E5_0" intLanes=":E5_0_0 :E5_1_0 :E5_12_0 :E5_3_0 :E5_4_0 :E5_13_0 :E5_6_0 :E5_7_0 :E5_14_0 :E5_9_0 :E5_10_0 :E5_15_0" shape="1396.80,1757.20 1403.20,1757.20 1403.64,1754.98 1404.20,1754.20 1404.98,1753.64 1405.98,1753.31 1407.20,1753.20 1407.20,1746.80 1404.98,1746.36 1404.20,1745.80 1403.64,1745.02 1403.31,1744.02 1403.20,1742.80 1396.80,1742.80 1396.36,1745.02 1395.80,1745.80 1395.02,1746.36 1394.02,1746.69 1392.80,1746.80 1392.80,1753.20 1395.02,1753.64 1395.80,1754.20 1396.36,1754.98 1396.69,1755.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E6" type="traffic_light" x="1400.00" y="2100.00" incLanes="E7E6_0 F6E6_0 E5E6_0 D6E6_0" intLanes=":E6_0_0 :E6_1_0 :E6_12_0 :E6_3_0 :E6_4_0 :E6_13_0 :E6_6_0 :E6_7_0 :E6_14_0 :E6_9_0 :E6_10_0 :E6_15_0" shape="1396.80,2107.20 1403.20,2107.20 1403.64,2104.98 1404.20,2104.20 1404.98,2103.64 1405.98,2103.31 1407.20,2103.20 1407.20,2096.80 1404.98,2096.36 1404.20,2095.80 1403.64,2095.02 1403.31,2094.02 1403.20,2092.80 1396.80,2092.80 1396.36,2095.02 1395.80,2095.80 1395.02,2096.36 1394.02,2096.69 1392.80,2096.80 1392.80,2103.20 1395.02,2103.64 1395.80,2104.20 1396.36,2104.98 1396.69,2105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E7" type="traffic_light" x="1400.00" y="2450.00" incLanes="E8E7_0 F7E7_0 E6E7_0 D7E7_0" intLanes=":E7_0_0 :E7_1_0 :E7_12_0 :E7_3_0 :E7_4_0 :E7_13_0 :E7_6_0 :E7_7_0 :E7_14_0 :E7_9_0 :E7_10_0 :E7_15_0" shape="1396.80,2457.20 1403.20,2457.20 1403.64,2454.98 1404.20,2454.20 1404.98,2453.64 1405.98,2453.31 1407.20,2453.20 1407.20,2446.80 1404.98,2446.36 1404.20,2445.80 1403.64,2445.02 1403.31,2444.02 1403.20,2442.80 1396.80,2442.80 1396.36,2445.02 1395.80,2445.80 1395.02,2446.36 1394.02,2446.69 1392.80,2446.80 1392.80,2453.20 1395.02,2453.64 1395.80,2454.20 1396.36,2454.98 1396.69,2455.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E8" type="traffic_light" x="1400.00" y="2800.00" incLanes="E9E8_0 F8E8_0 E7E8_0 D8E8_0" intLanes=":E8_0_0 :E8_1_0 :E8_12_0 :E8_3_0 :E8_4_0 :E8_13_0 :E8_6_0 :E8_7_0 :E8_14_0 :E8_9_0 :E8_10_0 :E8_15_0" shape="1396.80,2807.20 1403.20,2807.20 1403.64,2804.98 1404.20,2804.20 1404.98,2803.64 1405.98,2803.31 1407.20,2803.20 1407.20,2796.80 1404.98,2796.36 1404.20,2795.80 1403.64,2795.02 1403.31,2794.02 1403.20,2792.80 1396.80,2792.80 1396.36,2795.02 1395.80,2795.80 1395.02,2796.36 1394.02,2796.69 1392.80,2796.80 1392.80,2803.20 1395.02,2803.64 1395.80,2804.20 1396.36,2804.98 1396.69,2805.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E9" type="traffic_light" x="1400.00" y="3150.00" incLanes="F9E9_0 E8E9_0 D9E9_0" intLanes=":E9_0_0 :E9_6_0 :E9_2_0 :E9_3_0 :E9_4_0 :E9_5_0" shape="1407.20,3153.20 1407.20,3146.80 1404.98,3146.36 1404.20,3145.80 1403.64,3145.02 1403.31,3144.02 1403.20,3142.80 1396.80,3142.80 1396.36,3145.02 1395.80,3145.80 1395.02,3146.36 1394.02,3146.69 1392.80,3146.80 1392.80,3153.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="F0" type="traffic_light" x="1750.00" y="0.00" incLanes="F1F0_0 G0F0_0 E0F0_0" intLanes=":F0_0_0 :F0_1_0 :F0_2_0 :F0_3_0 :F0_4_0 :F0_6_0" shape="1746.80,7.20 1753.20,7.20 1753.64,4.98 1754.20,4.20 1754.98,3.64 1755.98,3.31 1757.20,3.20 1757.20,-3.20 1742.80,-3.20 1742.80,3.20 1745.02,3.64 1745.80,4.20 1746.36,4.98 1746.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="F1" type="traffic_light" x="1750.00" y="350.00" incLanes="F2F1_0 G1F1_0 F0F1_0 E1F1_0" intLanes=":F1_0_0 :F1_1_0 :F1_12_0 :F1_3_0 :F1_4_0 :F1_13_0 :F1_6_0 :F1_7_0 :F1_14_0 :F1_9_0 :F1_10_0 :F1_15_0" shape="1746.80,357.20 1753.20,357.20 1753.64,354.98 1754.20,354.20 1754.98,353.64 1755.98,353.31 1757.20,353.20 1757.20,346.80 1754.98,346.36 1754.20,345.80 1753.64,345.02 1753.31,344.02 1753.20,342.80 1746.80,342.80 1746.36,345.02 1745.80,345.80 1745.02,346.36 1744.02,346.69 1742.80,346.80 1742.80,353.20 1745.02,353.64 1745.80,354.20 1746.36,354.98 1746.69,355.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="F2" type="traffic_light" x="1750.00" y="700.00" incLanes="F3F2_0 G2F2_0 F1F2_0 E2F2_0" intLanes=":F2_0_0 :F2_1_0 :F2_12_0 :F2_3_0 :F2_4_0 :F2_13_0 :F2_6_0 :F2_7_0 :F2_14_0 :F2_9_0 :F2_10_0 :F2_15_0" shape="1746.80,707.20 1753.20,707.20 1753.64,704.98 1754.20,704.20 1754.98,703.64 1755.98,703.31 1757.20,703.20 1757.20,696.80 1754.98,696.36 1754.20,695.80 1753.64,695.02 1753.31,694.02 1753.20,692.80 1746.80,692.80 1746.36,695.02 1745.80,695.80 1745.02,696.36 1744.02,696.69 1742.80,696.80 1742.80,703.20 1745.02,703.64 1745.80,704.20 1746.36,704.98 1746.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="F3" type="traffic_light" x="1750.00" y="1050.00" incLanes="F4F3_0 G3F3_0 F2F3_0 E3F3_0" intLanes=":F3_0_0 :F3_1_0 :F3_12_0 :F3_3_0 :F3_4_0 :F3_13_0 :F3_6_0 :F3_7_0 :F3_14_0 :F3_9_0 :F3_10_0 :F3_15_0" shape="1746.80,1057.20 1753.20,1057.20 1753.64,1054.98 1754.20,1054.20 1754.98,1053.64 1755.98,1053.31 1757.20,1053.20 1757.20,1046.80 1754.98,1046.36 1754.20,1045.80 1753.64,1045.02 1753.31,1044.02 1753.20,1042.80 1746.80,1042.80 1746.36,1045.02 1745.80,1045.80 1745.02,1046.36 1744.02,1046.69 1742.80,1046.80 1742.80,1053.20 1745.02,1053.64 1745.80,1054.20 1746.36,1054.98 1746.69,1055.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="F4" type="traffic_light" x="1750.00" y="1400.00" incLanes="F5F4_0 G4F4_0 F3F4_0 E4F4_0" intLanes=":F4_0_0 :F4_1_0 :F4_12_0 :F4_3_0 :F4_4_0 :F4_13_0 :F4_6_0 :F4_7_0 :F4_14_0 :F4_9_0 :F4_10_0 :F4_15_0" shape="1746.80,1407.20 1753.20,1407.20 1753.64,1404.98 1754.20,1404.20 1754.98,1403.64 1755.98,1403.31 1757.20,1403.20 1757.20,1396.80 1754.98,1396.36 1754.20,1395.80 1753.64,1395.02 1753.31,1394.02 1753.20,1392.80 1746.80,1392.80 1746.36,1395.02 1745.80,1395.80 1745.02,1396.36 1744.02,1396.69 1742.80,1396.80 1742.80,1403.20 1745.02,1403.64 1745.80,1404.20 1746.36,1404.98 1746.69,1405.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="F5" type="traffic_light" x="1750.00" y="1750.00" incLanes="F6F5_0 G5F5_0 F4F5_0 E5F5_0" intLanes=":F5_0_0 :F5_1_0 :F5_12_0 :F5_3_0 :F5_4_0 :F5_13_0 :F5_6_0 :F5_7_0 :F5_14_0 :F5_9_0 :F5_10_0 :F5_15_0" shape="1746.80,1757.20 1753.20,1757.20 1753.64,1754.98 1754.20,1754.20 1754.98,1753.64 1755.98,1753.31 1757.20,1753.20 1757.20,1746.80 1754.98,1746.36 1754.20,1745.80 1753.64,1745.02 1753.31,1744.02 1753.20,1742.80 1746.80,1742.80 1746.36,1745.02 1745.80,1745.80 1745.02,1746.36 1744.02,1746.69 1742.80,1746.80 1742.80,1753.20 1745.02,1753.64 1745.80,1754.20 1746.36,1754.98 1746.69,1755.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="F6" type="traffic_light" x="1750.00" y="2100.00" incLanes="F7F6_0 G6F6_0 F5F6_0 E6F6_0" intLanes=":F6_0_0 :F6_1_0 :F6_12_0 :F6_3_0 :F6_4_0 :F6_13_0 :F6_6_0 :F6_7_0 :F6_14_0 :F6_9_0 :F6_10_0 :F6_15_0" shape="1746.80,2107.20 1753.20,2107.20 1753.64,2104.98 1754.20,2104.20 1754.98,2103.64 1755.98,2103.31 1757.20,2103.20 1757.20,2096.80 1754.98,2096.36 1754.20,2095.80 1753.64,2095.02 1753.31,2094.02 1753.20,2092.80 1746.80,2092.80 1746.36,2095.02 1745.80,2095.80 1745.02,2096.36 1744.02,2096.69 1742.80,2096.80 1742.80,2103.20 1745.02,2103.64 1745.80,2104.20 1746.36,2104.98 1746.69,2105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="F7" type="traffic_light" x="1750.00" y="2450.00" incLanes="F8F7_0 G7F7_0 F6F7_0 E7F7_0" intLanes=":F7_0_0 :F7_1_0 :F7_12_0 :F7_3_0 :F7_4_0 :F7_13_0 :F7_6_0 :F7_7_0 :F7_14_0 :F7_9_0 :F7_10_0 :F7_15_0" shape="1746.80,2457.20 1753.20,2457.20 1753.64,2454.98 1754.20,2454.20 1754.98,2453.64 1755.98,2453.31 1757.20,2453.20 1757.20,2446.80 1754.98,2446.36 1754.20,2445.80 1753.64,2445.02 1753.31,2444.02 1753.20,2442.80 1746.80,2442.80 1746.36,2445.02 1745.80,2445.80 1745.02,2446.36 1744.02,2446.69 1742.80,2446.80 1742.80,2453.20 1745.02,2453.64 1745.80,2454.20 1746.36,2454.98 1746.69,2455.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="F8" type="traffic_light" x="1750.00" y="2800.00" incLanes="F9F8_0 G8F8_0 F7F8_0 E8F8_0" intLanes=":F8_0_0 :F8_1_0 :F8_12_0 :F8_3_0 :F8_4_0 :F8_13_0 :F8_6_0 :F8_7_0 :F8_14_0 :F8_9_0 :F8_10_0 :F8_15_0" shape="1746.80,2807.20 1753.20,2807.20 1753.64,2804.98 1754.20,2804.20 1754.98,2803.64 1755.98,2803.31 1757.20,2803.20 1757.20,2796.80 1754.98,2796.36 1754.20,2795.80 1753.64,2795.02 1753.31,2794.02 1753.20,2792.80 1746.80,2792.80 1746.36,2795.02 1745.80,2795.80 1745.02,2796.36 1744.02,2796.69 1742.80,2796.80 1742.80,2803.20 1745.02,2803.64 1745.80,2804.20 1746.36,2804.98 1746.69,2805.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="F9" type="traffic_light" x="1750.00" y="3150.00" incLanes="G9F9_0 F8F9_0 E9F9_0" intLanes=":F9_0_0 :F9_6_0 :F9_2_0 :F9_3_0 :F9_4_0 :F9_5_0" shape="1757.20,3153.20 1757.20,3146.80 1754.98,3146.36 1754.20,3145.80 1753.64,3145.02 1753.31,3144.02 1753.20,3142.80 1746.80,3142.80 1746.36,3145.02 1745.80,3145.80 1745.02,3146.36 1744.02,3146.69 1742.80,3146.80 1742.80,3153.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="G0" type="traffic_light" x="2100.00" y="0.00" incLanes="G1G0_0 H0G0_0 F0G0_0" intLanes=":G0_0_0 :G0_1_0 :G0_2_0 :G0_3_0 :G0_4_0 :G0_6_0" shape="2096.80,7.20 2103.20,7.20 2103.64,4.98 2104.20,4.20 2104.98,3.64 2105.98,3.31 2107.20,3.20 2107.20,-3.20 2092.80,-3.20 2092.80,3.20 2095.02,3.64 2095.80,4.20 2096.36,4.98 2096.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="G1" type="traffic_light" x="2100.00" y="350.00" incLanes="G2G1_0 H1G1_0 G0G1_0 F1G1_0" intLanes=":G1_0_0 :G1_1_0 :G1_12_0 :G1_3_0 :G1_4_0 :G1_13_0 :G1_6_0 :G1_7_0 :G1_14_0 :G1_9_0 :G1_10_0 :G1_15_0" shape="2096.80,357.20 2103.20,357.20 2103.64,354.98 2104.20,354.20 2104.98,353.64 2105.98,353.31 2107.20,353.20 2107.20,346.80 2104.98,346.36 2104.20,345.80 2103.64,345.02 2103.31,344.02 2103.20,342.80 2096.80,342.80 2096.36,345.02 2095.80,345.80 2095.02,346.36 2094.02,346.69 2092.80,346.80 2092.80,353.20 2095.02,353.64 2095.80,354.20 2096.36,354.98 2096.69,355.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="G2" type="traffic_light" x="2100.00" y="700.00" incLanes="G3G2_0 H2G2_0 G1G2_0 F2G2_0" intLanes=":G2_0_0 :G2_1_0 :G2_12_0 :G2_3_0 :G2_4_0 :G2_13_0 :G2_6_0 :G2_7_0 :G2_14_0 :G2_9_0 :G2_10_0 :G2_15_0" shape="2096.80,707.20 2103.20,707.20 2103.64,704.98 2104.20,704.20 2104.98,703.64 2105.98,703.31 2107.20,703.20 2107.20,696.80 2104.98,696.36 2104.20,695.80 2103.64,695.02 2103.31,694.02 2103.20,692.80 2096.80,692.80 2096.36,695.02 2095.80,695.80 2095.02,696.36 2094.02,696.69 2092.80,696.80 2092.80,703.20 2095.02,703.64 2095.80,704.20 2096.36,704.98 2096.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="G3" type="traffic_light" x="2100.00" y="1050.00" incLanes="G4G3_0 H3G3_0 G2G3_0 F3G3_0" intLanes=":G3_0_0 :G3_1_0 :G3_12_0 :G3_3_0 :G3_4_0 :G3_13_0 :G3_6_0 :G3_7_0 :G3_14_0 :G3_9_0 :G3_10_0 :G3_15_0" shape="2096.80,1057.20 2103.20,1057.20 2103.64,1054.98 2104.20,1054.20 2104.98,1053.64 2105.98,1053.31 2107.20,1053.20 2107.20,1046.80 2104.98,1046.36 2104.20,1045.80 2103.64,1045.02 2103.31,1044.02 2103.20,1042.80 2096.80,1042.80 2096.36,1045.02 2095.80,1045.80 2095.02,1046.36 2094.02,1046.69 2092.80,1046.80 2092.80,1053.20 2095.02,1053.64 2095.80,1054.20 2096.36,1054.98 2096.69,1055.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="G4" type="traffic_light" x="2100.00" y="1400.00" incLanes="G5G4_0 H4G4_0 G3G4_0 F4G4_0" intLanes=":G4_0_0 :G4_1_0 :G4_12_0 :G4_3_0 :G4_4_0 :G4_13_0 :G4_6_0 :G4_7_0 :G4_14_0 :G4_9_0 :G4_10_0 :G4_15_0" shape="2096.80,1407.20 2103.20,1407.20 2103.64,1404.98 2104.20,1404.20 2104.98,1403.64 2105.98,1403.31 2107.20,1403.20 2107.20,1396.80 2104.98,1396.36 2104.20,1395.80 2103.64,1395.02 2103.31,1394.02 2103.20,1392.80 2096.80,1392.80 2096.36,1395.02 2095.80,1395.80 2095.02,1396.36 2094.02,1396.69 2092.80,1396.80 2092.80,1403.20 2095.02,1403.64 2095.80,1404.20 2096.36,1404.98 2096.69,1405.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="G5" type="traffic_light" x="2100.00" y="1750.00" incLanes="G6G5_0 H5G5_0 G4G5_0 F5G5_0" intLanes=":G5_0_0 :G5_1_0 :G5_12_0 :G5_3_0 :G5_4_0 :G5_13_0 :G5_6_0 :G5_7_0 :G5_14_0 :G5_9_0 :G5_10_0 :G5_15_0" shape="2096.80,1757.20 2103.20,1757.20 2103.64,1754.98 2104.20,1754.20 2104.98,1753.64 2105.98,1753.31 2107.20,1753.20 2107.20,1746.80 2104.98,1746.36 2104.20,1745.80 2103.64,1745.02 2103.31,1744.02 2103.20,1742.80 2096.80,1742.80 2096.36,1745.02 2095.80,1745.80 2095.02,1746.36 2094.02,1746.69 2092.80,1746.80 2092.80,1753.20 2095.02,1753.64 2095.80,1754.20 2096.36,1754.98 2096.69,1755.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="G6" type="traffic_light" x="2100.00" y="2100.00" incLanes="G7G6_0 H6G6_0 G5G6_0 F6G6_0" intLanes=":G6_0_0 :G6_1_0 :G6_12_0 :G6_3_0 :G6_4_0 :G6_13_0 :G6_6_0 :G6_7_0 :G6_14_0 :G6_9_0 :G6_10_0 :G6_15_0" shape="2096.80,2107.20 2103.20,2107.20 2103.64,2104.98 2104.20,2104.20 2104.98,2103.64 2105.98,2103.31 2107.20,2103.20 2107.20,2096.80 2104.98,2096.36 2104.20,2095.80 2103.64,2095.02 2103.31,2094.02 2103.20,2092.80 2096.80,2092.80 2096.36,2095.02 2095.80,2095.80 2095.02,2096.36 2094.02,2096.69 2092.80,2096.80 2092.80,2103.20 2095.02,2103.64 2095.80,2104.20 2096.36,2104.98 2096.69,2105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="G7" type="traffic_light" x="2100.00" y="2450.00" incLanes="G8G7_0 H7G7_0 G6G7_0 F7G7_0" intLanes=":G7_0_0 :G7_1_0 :G7_12_0 :G7_3_0 :G7_4_0 :G7_13_0 :G7_6_0 :G7_7_0 :G7_14_0 :G7_9_0 :G7_10_0 :G7_15_0" shape="2096.80,2457.20 2103.20,2457.20 2103.64,2454.98 2104.20,2454.20 2104.98,2453.64 2105.98,2453.31 2107.20,2453.20 2107.20,2446.80 2104.98,2446.36 2104.20,2445.80 2103.64,2445.02 2103.31,2444.02 2103.20,2442.80 2096.80,2442.80 2096.36,2445.02 2095.80,2445.80 2095.02,2446.36 2094.02,2446.69 2092.80,2446.80 2092.80,2453.20 2095.02,2453.64 2095.80,2454.20 2096.36,2454.98 2096.69,2455.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="G8" type="traffic_light" x="2100.00" y="2800.00" incLanes="G9G8_0 H8G8_0 G7G8_0 F8G8_0" intLanes=":G8_0_0 :G8_1_0 :G8_12_0 :G8_3_0 :G8_4_0 :G8_13_0 :G8_6_0 :G8_7_0 :G8_14_0 :G8_9_0 :G8_10_0 :G8_15_0" shape="2096.80,2807.20 2103.20,2807.20 2103.64,2804.98 2104.20,2804.20 2104.98,2803.64 2105.98,2803.31 2107.20,2803.20 2107.20,2796.80 2104.98,2796.36 2104.20,2795.80 2103.64,2795.02 2103.31,2794.02 2103.20,2792.80 2096.80,2792.80 2096.36,2795.02 2095.80,2795.80 2095.02,2796.36 2094.02,2796.69 2092.80,2796.80 2092.80,2803.20 2095.02,2803.64 2095.80,2804.20 2096.36,2804.98 2096.69,2805.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="G9" type="traffic_light" x="2100.00" y="3150.00" incLanes="H9G9_0 G8G9_0 F9G9_0" intLanes=":G9_0_0 :G9_6_0 :G9_2_0 :G9_3_0 :G9_4_0 :G9_5_0" shape="2107.20,3153.20 2107.20,3146.80 2104.98,3146.36 2104.20,3145.80 2103.64,3145.02 2103.31,3144.02 2103.20,3142.80 2096.80,3142.80 2096.36,3145.02 2095.80,3145.80 2095.02,3146.36 2094.02,3146.69 2092.80,3146.80 2092.80,3153.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="H0" type="traffic_light" x="2450.00" y="0.00" incLanes="H1H0_0 I0H0_0 G0H0_0" intLanes=":H0_0_0 :H0_1_0 :H0_2_0 :H0_3_0 :H0_4_0 :H0_6_0" shape="2446.80,7.20 2453.20,7.20 2453.64,4.98 2454.20,4.20 2454.98,3.64 2455.98,3.31 2457.20,3.20 2457.20,-3.20 2442.80,-3.20 2442.80,3.20 2445.02,3.64 2445.80,4.20 2446.36,4.98 2446.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="H1" type="traffic_light" x="2450.00" y="350.00" incLanes="H2H1_0 I1H1_0 H0H1_0 G1H1_0" intLanes=":H1_0_0 :H1_1_0 :H1_12_0 :H1_3_0 :H1_4_0 :H1_13_0 :H1_6_0 :H1_7_0 :H1_14_0 :H1_9_0 :H1_10_0 :H1_15_0" shape="2446.80,357.20 2453.20,357.20 2453.64,354.98 2454.20,354.20 2454.98,353.64 2455.98,353.31 2457.20,353.20 2457.20,346.80 2454.98,346.36 2454.20,345.80 2453.64,345.02 2453.31,344.02 2453.20,342.80 2446.80,342.80 2446.36,345.02 2445.80,345.80 2445.02,346.36 2444.02,346.69 2442.80,346.80 2442.80,353.20 2445.02,353.64 2445.80,354.20 2446.36,354.98 2446.69,355.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="H2" type="traffic_light" x="2450.00" y="700.00" incLanes="H3H2_0 I2H2_0 H1H2_0 G2H2_0" intLanes=":H2_0_0 :H2_1_0 :H2_12_0 :H2_3_0 :H2_4_0 :H2_13_0 :H2_6_0 :H2_7_0 :H2_14_0 :H2_9_0 :H2_10_0 :H2_15_0" shape="2446.80,707.20 2453.20,707.20 2453.64,704.98 2454.20,704.20 2454.98,703.64 2455.98,703.31 2457.20,703.20 2457.20,696.80 2454.98,696.36 2454.20,695.80 2453.64,695.02 2453.31,694.02 2453.20,692.80 2446.80,692.80 2446.36,695.02 2445.80,695.80 2445.02,696.36 2444.02,696.69 2442.80,696.80 2442.80,703.20 2445.02,703.64 2445.80,704.20 2446.36,704.98 2446.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="H3" type="traffic_light" x="2450.00" y="1050.00" incLanes="H4H3_0 I3H3_0 H2H3_0 G3H3_0" intLanes=":H3_0_0 :H3_1_0 :H3_12_0 :H3_3_0 :H3_4_0 :H3_13_0 :H3_6_0 :H3_7_0 :H3_14_0 :H3_9_0 :H3_10_0 :H3_15_0" shape="2446.80,1057.20 2453.20,1057.20 2453.64,1054.98 2454.20,1054.20 2454.98,1053.64 2455.98,1053.31 2457.20,1053.20 2457.20,1046.80 2454.98,1046.36 2454.20,1045.80 2453.64,1045.02 2453.31,1044.02 2453.20,1042.80 2446.80,1042.80 2446.36,1045.02 2445.80,1045.80 2445.02,1046.36 2444.02,1046.69 2442.80,1046.80 2442.80,1053.20 2445.02,1053.64 2445.80,1054.20 2446.36,1054.98 2446.69,1055.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="H4" type="traffic_light" x="2450.00" y="1400.00" incLanes="H5H4_0 I4H4_0 H3H4_0 G4H4_0" intLanes=":H4_0_0 :H4_1_0 :H4_12_0 :H4_3_0 :H4_4_0 :H4_13_0 :H4_6_0 :H4_7_0 :H4_14_0 :H4_9_0 :H4_10_0 :H4_15_0" shape="2446.80,1407.20 2453.20,1407.20 2453.64,1404.98 2454.20,1404.20 2454.98,1403.64 2455.98,1403.31 2457.20,1403.20 2457.20,1396.80 2454.98,1396.36 2454.20,1395.80 2453.64,1395.02 2453.31,1394.02 2453.20,1392.80 2446.80,1392.80 2446.36,1395.02 2445.80,1395.80 2445.02,1396.36 2444.02,1396.69 2442.80,1396.80 2442.80,1403.20 2445.02,1403.64 2445.80,1404.20 2446.36,1404.98 2446.69,1405.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="H5" type="traffic_light" x="2450.00" y="1750.00" incLanes="H6H5_0 I5H5_0 H4H5_0 G5H5_0" intLanes=":H5_0_0 :H5_1_0 :H5_12_0 :H5_3_0 :H5_4_0 :H5_13_0 :H5_6_0 :H5_7_0 :H5_14_0 :H5_9_0 :H5_10_0 :H5_15_0" shape="2446.80,1757.20 2453.20,1757.20 2453.64,1754.98 2454.20,1754.20 2454.98,1753.64 2455.98,1753.31 2457.20,1753.20 2457.20,1746.80 2454.98,1746.36 2454.20,1745.80 2453.64,1745.02 2453.31,1744.02 2453.20,1742.80 2446.80,1742.80 2446.36,1745.02 2445.80,1745.80 2445.02,1746.36 2444.02,1746.69 2442.80,1746.80 2442.80,1753.20 2445.02,1753.64 2445.80,1754.20 2446.36,1754.98 2446.69,1755.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="H6" type="traffic_light" x="2450.00" y="2100.00" incLanes="H7H6_0 I6H6_0 H5H6_0 G6H6_0" intLanes=":H6_0_0 :H6_1_0 :H6_12_0 :H6_3_0 :H6_4_0 :H6_13_0 :H6_6_0 :H6_7_0 :H6_14_0 :H6_9_0 :H6_10_0 :H6_15_0" shape="2446.80,2107.20 2453.20,2107.20 2453.64,2104.98 2454.20,2104.20 2454.98,2103.64 2455.98,2103.31 2457.20,2103.20 2457.20,2096.80 2454.98,2096.36 2454.20,2095.80 2453.64,2095.02 2453.31,2094.02 2453.20,2092.80 2446.80,2092.80 2446.36,2095.02 2445.80,2095.80 2445.02,2096.36 2444.02,2096.69 2442.80,2096.80 2442.80,2103.20 2445.02,2103.64 2445.80,2104.20 2446.36,2104.98 2446.69,2105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="H7" type="traffic_light" x="2450.00" y="2450.00" incLanes="H8H7_0 I7H7_0 H6H7_0 G7H7_0" intLanes=":H7_0_0 :H7_1_0 :H7_12_0 :H7_3_0 :H7_4_0 :H7_13_0 :H7_6_0 :H7_7_0 :H7_14_0 :H7_9_0 :H7_10_0 :H7_15_0" shape="2446.80,2457.20 2453.20,2457.20 2453.64,2454.98 2454.20,2454.20 2454.98,2453.64 2455.98,2453.31 2457.20,2453.20 2457.20,2446.80 2454.98,2446.36 2454.20,2445.80 2453.64,2445.02 2453.31,2444.02 2453.20,2442.80 2446.80,2442.80 2446.36,2445.02 2445.80,2445.80 2445.02,2446.36 2444.02,2446.69 2442.80,2446.80 2442.80,2453.20 2445.02,2453.64 2445.80,2454.20 2446.36,2454.98 2446.69,2455.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="H8" type="traffic_light" x="2450.00" y="2800.00" incLanes="H9H8_0 I8H8_0 H7H8_0 G8H8_0" intLanes=":H8_0_0 :H8_1_0 :H8_12_0 :H8_3_0 :H8_4_0 :H8_13_0 :H8_6_0 :H8_7_0 :H8_14_0 :H8_9_0 :H8_10_0 :H8_15_0" shape="2446.80,2807.20 2453.20,2807.20 2453.64,2804.98 2454.20,2804.20 2454.98,2803.64 2455.98,2803.31 2457.20,2803.20 2457.20,2796.80 2454.98,2796.36 2454.20,2795.80 2453.64,2795.02 2453.31,2794.02 2453.20,2792.80 2446.80,2792.80 2446.36,2795.02 2445.80,2795.80 2445.02,2796.36 2444.02,2796.69 2442.80,2796.80 2442.80,2803.20 2445.02,2803.64 2445.80,2804.20 2446.36,2804.98 2446.69,2805.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="H9" type="traffic_light" x="2450.00" y="3150.00" incLanes="I9H9_0 H8H9_0 G9H9_0" intLanes=":H9_0_0 :H9_6_0 :H9_2_0 :H9_3_0 :H9_4_0 :H9_5_0" shape="2457.20,3153.20 2457.20,3146.80 2454.98,3146.36 2454.20,3145.80 2453.64,3145.02 2453.31,3144.02 2453.20,3142.80 2446.80,3142.80 2446.36,3145.02 2445.80,3145.80 2445.02,3146.36 2444.02,3146.69 2442.80,3146.80 2442.80,3153.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="I0" type="traffic_light" x="2800.00" y="0.00" incLanes="I1I0_0 J0I0_0 H0I0_0" intLanes=":I0_0_0 :I0_1_0 :I0_2_0 :I0_3_0 :I0_4_0 :I0_6_0" shape="2796.80,7.20 2803.20,7.20 2803.64,4.98 2804.20,4.20 2804.98,3.64 2805.98,3.31 2807.20,3.20 2807.20,-3.20 2792.80,-3.20 2792.80,3.20 2795.02,3.64 2795.80,4.20 2796.36,4.98 2796.69,5.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="I1" type="traffic_light" x="2800.00" y="350.00" incLanes="I2I1_0 J1I1_0 I0I1_0 H1I1_0" intLanes=":I1_0_0 :I1_1_0 :I1_12_0 :I1_3_0 :I1_4_0 :I1_13_0 :I1_6_0 :I1_7_0 :I1_14_0 :I1_9_0 :I1_10_0 :I1_15_0" shape="2796.80,357.20 2803.20,357.20 2803.64,354.98 2804.20,354.20 2804.98,353.64 2805.98,353.31 2807.20,353.20 2807.20,346.80 2804.98,346.36 2804.20,345.80 2803.64,345.02 2803.31,344.02 2803.20,342.80 2796.80,342.80 2796.36,345.02 2795.80,345.80 2795.02,346.36 2794.02,346.69 2792.80,346.80 2792.80,353.20 2795.02,353.64 2795.80,354.20 2796.36,354.98 2796.69,355.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="I2" type="traffic_light" x="2800.00" y="700.00" incLanes="I3I2_0 J2I2_0 I1I2_0 H2I2_0" intLanes=":I2_0_0 :I2_1_0 :I2_12_0 :I2_3_0 :I2_4_0 :I2_13_0 :I2_6_0 :I2_7_0 :I2_14_0 :I2_9_0 :I2_10_0 :I2_15_0" shape="2796.80,707.20 2803.20,707.20 2803.64,704.98 2804.20,704.20 2804.98,703.64 2805.98,703.31 2807.20,703.20 2807.20,696.80 2804.98,696.36 2804.20,695.80 2803.64,695.02 2803.31,694.02 2803.20,692.80 2796.80,692.80 2796.36,695.02 2795.80,695.80 2795.02,696.36 2794.02,696.69 2792.80,696.80 2792.80,703.20 2795.02,703.64 2795.80,704.20 2796.36,704.98 2796.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="I3" type="traffic_light" x="2800.00" y="1050.00" incLanes="I4I3_0 J3I3_0 I2I3_0 H3I3_0" intLanes=":I3_0_0 :I3_1_0 :I3_12_0 :I3_3_0 :I3_4_0 :I3_13_0 :I3_6_0 :I3_7_0 :I3_14_0 :I3_9_0 :I3_10_0 :I3_15_0" shape="2796.80,1057.20 2803.20,1057.20 2803.64,1054.98 2804.20,1054.20 2804.98,1053.64 2805.98,1053.31 2807.20,1053.20 2807.20,1046.80 2804.98,1046.36 2804.20,1045.80 2803.64,1045.02 2803.31,1044.02 2803.20,1042.80 2796.80,1042.80 2796.36,1045.02 2795.80,1045.80 2795.02,1046.36 2794.02,1046.69 2792.80,1046.80 2792.80,1053.20 2795.02,1053.64 2795.80,1054.20 2796.36,1054.98 2796.69,1055.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="I4" type="traffic_light" x="2800.00" y="1400.00" incLanes="I5I4_0 J4I4_0 I3I4_0 H4I4_0" intLanes=":I4_0_0 :I4_1_0 :I4_12_0 :I4_3_0 :I4_4_0 :I4_13_0 :I4_6_0 :I4_7_0 :I4_14_0 :I4_9_0 :I4_10_0 :I4_15_0" shape="2796.80,1407.20 2803.20,1407.20 2803.64,1404.98 2804.20,1404.20 2804.98,1403.64 2805.98,1403.31 2807.20,1403.20 2807.20,1396.80 2804.98,1396.36 2804.20,1395.80 2803.64,1395.02 2803.31,1394.02 2803.20,1392.80 2796.80,1392.80 2796.36,1395.02 2795.80,1395.80 2795.02,1396.36 2794.02,1396.69 2792.80,1396.80 2792.80,1403.20 2795.02,1403.64 2795.80,1404.20 2796.36,1404.98 2796.69,1405.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="I5" type="traffic_light" x="2800.00" y="1750.00" incLanes="I6I5_0 J5I5_0 I4I5_0 H5I5_0" intLanes=":I5_0_0 :I5_1_0 :I5_12_0 :I5_3_0 :I5_4_0 :I5_13_0 :I5_6_0 :I5_7_0 :I5_14_0 :I5_9_0 :I5_10_0 :I5_15_0" shape="2796.80,1757.20 2803.20,1757.20 2803.64,1754.98 2804.20,1754.20 2804.98,1753.64 2805.98,1753.31 2807.20,1753.20 2807.20,1746.80 2804.98,1746.36 2804.20,1745.80 2803.64,1745.02 2803.31,1744.02 2803.20,1742.80 2796.80,1742.80 2796.36,1745.02 2795.80,1745.80 2795.02,1746.36 2794.02,1746.69 2792.80,1746.80 2792.80,1753.20 2795.02,1753.64 2795.80,1754.20 2796.36,1754.98 2796.69,1755.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="I6" type="traffic_light" x="2800.00" y="2100.00" incLanes="I7I6_0 J6I6_0 I5I6_0 H6I6_0" intLanes=":I6_0_0 :I6_1_0 :I6_12_0 :I6_3_0 :I6_4_0 :I6_13_0 :I6_6_0 :I6_7_0 :I6_14_0 :I6_9_0 :I6_10_0 :I6_15_0" shape="2796.80,2107.20 2803.20,2107.20 2803.64,2104.98 2804.20,2104.20 2804.98,2103.64 2805.98,2103.31 2807.20,2103.20 2807.20,2096.80 2804.98,2096.36 2804.20,2095.80 2803.64,2095.02 2803.31,2094.02 2803.20,2092.80 2796.80,2092.80 2796.36,2095.02 2795.80,2095.80 2795.02,2096.36 2794.02,2096.69 2792.80,2096.80 2792.80,2103.20 2795.02,2103.64 2795.80,2104.20 2796.36,2104.98 2796.69,2105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="I7" type="traffic_light" x="2800.00" y="2450.00" incLanes="I8I7_0 J7I7_0 I6I7_0 H7I7_0" intLanes=":I7_0_0 :I7_1_0 :I7_12_0 :I7_3_0 :I7_4_0 :I7_13_0 :I7_6_0 :I7_7_0 :I7_14_0 :I7_9_0 :I7_10_0 :I7_15_0" shape="2796.80,2457.20 2803.20,2457.20 2803.64,2454.98 2804.20,2454.20 2804.98,2453.64 2805.98,2453.31 2807.20,2453.20 2807.20,2446.80 2804.98,2446.36 2804.20,2445.80 2803.64,2445.02 2803.31,2444.02 2803.20,2442.80 2796.80,2442.80 2796.36,2445.02 2795.80,2445.80 2795.02,2446.36 2794.02,2446.69 2792.80,2446.80 2792.80,2453.20 2795.02,2453.64 2795.80,2454.20 2796.36,2454.98 2796.69,2455.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="I8" type="traffic_light" x="2800.00" y="2800.00" incLanes="I9I8_0 J8I8_0 I7I8_0 H8I8_0" intLanes=":I8_0_0 :I8_1_0 :I8_12_0 :I8_3_0 :I8_4_0 :I8_13_0 :I8_6_0 :I8_7_0 :I8_14_0 :I8_9_0 :I8_10_0 :I8_15_0" shape="2796.80,2807.20 2803.20,2807.20 2803.64,2804.98 2804.20,2804.20 2804.98,2803.64 2805.98,2803.31 2807.20,2803.20 2807.20,2796.80 2804.98,2796.36 2804.20,2795.80 2803.64,2795.02 2803.31,2794.02 2803.20,2792.80 2796.80,2792.80 2796.36,2795.02 2795.80,2795.80 2795.02,2796.36 2794.02,2796.69 2792.80,2796.80 2792.80,2803.20 2795.02,2803.64 2795.80,2804.20 2796.36,2804.98 2796.69,2805.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="I9" type="traffic_light" x="2800.00" y="3150.00" incLanes="J9I9_0 I8I9_0 H9I9_0" intLanes=":I9_0_0 :I9_6_0 :I9_2_0 :I9_3_0 :I9_4_0 :I9_5_0" shape="2807.20,3153.20 2807.20,3146.80 2804.98,3146.36 2804.20,3145.80 2803.64,3145.02 2803.31,3144.02 2803.20,3142.80 2796.80,3142.80 2796.36,3145.02 2795.80,3145.80 2795.02,3146.36 2794.02,3146.69 2792.80,3146.80 2792.80,3153.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J0" type="traffic_light" x="3150.00" y="0.00" incLanes="J1J0_0 I0J0_0" intLanes=":J0_0_0 :J0_1_0" shape="3146.80,3.20 3153.20,3.20 3152.49,-0.36 3151.60,-1.60 3150.36,-2.49 3148.76,-3.02 3146.80,-3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J1" type="traffic_light" x="3150.00" y="350.00" incLanes="J2J1_0 J0J1_0 I1J1_0" intLanes=":J1_0_0 :J1_1_0 :J1_2_0 :J1_6_0 :J1_4_0 :J1_5_0" shape="3146.80,357.20 3153.20,357.20 3153.20,342.80 3146.80,342.80 3146.36,345.02 3145.80,345.80 3145.02,346.36 3144.02,346.69 3142.80,346.80 3142.80,353.20 3145.02,353.64 3145.80,354.20 3146.36,354.98 3146.69,355.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J2" type="traffic_light" x="3150.00" y="700.00" incLanes="J3J2_0 J1J2_0 I2J2_0" intLanes=":J2_0_0 :J2_1_0 :J2_2_0 :J2_6_0 :J2_4_0 :J2_5_0" shape="3146.80,707.20 3153.20,707.20 3153.20,692.80 3146.80,692.80 3146.36,695.02 3145.80,695.80 3145.02,696.36 3144.02,696.69 3142.80,696.80 3142.80,703.20 3145.02,703.64 3145.80,704.20 3146.36,704.98 3146.69,705.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J3" type="traffic_light" x="3150.00" y="1050.00" incLanes="J4J3_0 J2J3_0 I3J3_0" intLanes=":J3_0_0 :J3_1_0 :J3_2_0 :J3_6_0 :J3_4_0 :J3_5_0" shape="3146.80,1057.20 3153.20,1057.20 3153.20,1042.80 3146.80,1042.80 3146.36,1045.02 3145.80,1045.80 3145.02,1046.36 3144.02,1046.69 3142.80,1046.80 3142.80,1053.20 3145.02,1053.64 3145.80,1054.20 3146.36,1054.98 3146.69,1055.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J4" type="traffic_light" x="3150.00" y="1400.00" incLanes="J5J4_0 J3J4_0 I4J4_0" intLanes=":J4_0_0 :J4_1_0 :J4_2_0 :J4_6_0 :J4_4_0 :J4_5_0" shape="3146.80,1407.20 3153.20,1407.20 3153.20,1392.80 3146.80,1392.80 3146.36,1395.02 3145.80,1395.80 3145.02,1396.36 3144.02,1396.69 3142.80,1396.80 3142.80,1403.20 3145.02,1403.64 3145.80,1404.20 3146.36,1404.98 3146.69,1405.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J5" type="traffic_light" x="3150.00" y="1750.00" incLanes="J6J5_0 J4J5_0 I5J5_0" intLanes=":J5_0_0 :J5_1_0 :J5_2_0 :J5_6_0 :J5_4_0 :J5_5_0" shape="3146.80,1757.20 3153.20,1757.20 3153.20,1742.80 3146.80,1742.80 3146.36,1745.02 3145.80,1745.80 3145.02,1746.36 3144.02,1746.69 3142.80,1746.80 3142.80,1753.20 3145.02,1753.64 3145.80,1754.20 3146.36,1754.98 3146.69,1755.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J6" type="traffic_light" x="3150.00" y="2100.00" incLanes="J7J6_0 J5J6_0 I6J6_0" intLanes=":J6_0_0 :J6_1_0 :J6_2_0 :J6_6_0 :J6_4_0 :J6_5_0" shape="3146.80,2107.20 3153.20,2107.20 3153.20,2092.80 3146.80,2092.80 3146.36,2095.02 3145.80,2095.80 3145.02,2096.36 3144.02,2096.69 3142.80,2096.80 3142.80,2103.20 3145.02,2103.64 3145.80,2104.20 3146.36,2104.98 3146.69,2105.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J7" type="traffic_light" x="3150.00" y="2450.00" incLanes="J8J7_0 J6J7_0 I7J7_0" intLanes=":J7_0_0 :J7_1_0 :J7_2_0 :J7_6_0 :J7_4_0 :J7_5_0" shape="3146.80,2457.20 3153.20,2457.20 3153.20,2442.80 3146.80,2442.80 3146.36,2445.02 3145.80,2445.80 3145.02,2446.36 3144.02,2446.69 3142.80,2446.80 3142.80,2453.20 3145.02,2453.64 3145.80,2454.20 3146.36,2454.98 3146.69,2455.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J8" type="traffic_light" x="3150.00" y="2800.00" incLanes="J9J8_0 J7J8_0 I8J8_0" intLanes=":J8_0_0 :J8_1_0 :J8_2_0 :J8_6_0 :J8_4_0 :J8_5_0" shape="3146.80,2807.20 3153.20,2807.20 3153.20,2792.80 3146.80,2792.80 3146.36,2795.02 3145.80,2795.80 3145.02,2796.36 3144.02,2796.69 3142.80,2796.80 3142.80,2803.20 3145.02,2803.64 3145.80,2804.20 3146.36,2804.98 3146.69,2805.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J9" type="traffic_light" x="3150.00" y="3150.00" incLanes="J8J9_0 I9J9_0" intLanes=":J9_0_0 :J9_1_0" shape="3153.20,3146.80 3146.80,3146.80 3146.80,3153.20 3150.36,3152.49 3151.60,3151.60 3152.49,3150.36 3153.02,3148.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="-0.96" y="353.20" incLanes=":A1_1_0 A0A1_0" intLanes=":A1_3_0 :A1_4_0 :A1_5_0"/>
    <junction id=":A2_6_0" type="internal" x="-0.96" y="703.20" incLanes=":A2_1_0 A1A2_0" intLanes=":A2_3_0 :A2_4_0 :A2_5_0"/>
    <junction id=":A3_6_0" type="internal" x="-0.96" y="1053.20" incLanes=":A3_1_0 A2A3_0" intLanes=":A3_3_0 :A3_4_0 :A3_5_0"/>
    <junction id=":A4_6_0" type="internal" x="-0.96" y="1403.20" incLanes=":A4_1_0 A3A4_0" intLanes=":A4_3_0 :A4_4_0 :A4_5_0"/>
    <junction id=":A5_6_0" type="internal" x="-0.96" y="1753.20" incLanes=":A5_1_0 A4A5_0" intLanes=":A5_3_0 :A5_4_0 :A5_5_0"/>
    <junction id=":A6_6_0" type="internal" x="-0.96" y="2103.20" incLanes=":A6_1_0 A5A6_0" intLanes=":A6_3_0 :A6_4_0 :A6_5_0"/>
    <junction id=":A7_6_0" type="internal" x="-0.96" y="2453.20" incLanes=":A7_1_0 A6A7_0" intLanes=":A7_3_0 :A7_4_0 :A7_5_0"/>
    <junction id=":A8_6_0" type="internal" x="-0.96" y="2803.20" incLanes=":A8_1_0 A7A8_0" intLanes=":A8_3_0 :A8_4_0 :A8_5_0"/>
    <junction id=":B0_6_0" type="internal" x="346.80" y="-0.96" incLanes=":B0_5_0 C0B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_3_0"/>
    <junction id=":B1_12_0" type="internal" x="349.04" y="353.20" incLanes=":B1_2_0 B0B1_0" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="353.20" y="350.96" incLanes=":B1_5_0 A1B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0"/>
    <junction id=":B1_14_0" type="internal" x="350.96" y="346.80" incLanes=":B1_8_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_15_0" type="internal" x="346.80" y="349.04" incLanes=":B1_11_0 C1B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0"/>
    <junction id=":B2_12_0" type="internal" x="349.04" y="703.20" incLanes=":B2_2_0 B1B2_0" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_13_0" type="internal" x="353.20" y="700.96" incLanes=":B2_5_0 A2B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0"/>
    <junction id=":B2_14_0" type="internal" x="350.96" y="696.80" incLanes=":B2_8_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_15_0" type="internal" x="346.80" y="699.04" incLanes=":B2_11_0 C2B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0"/>
    <junction id=":B3_12_0" type="internal" x="349.04" y="1053.20" incLanes=":B3_2_0 B2B3_0" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_13_0" type="internal" x="353.20" y="1050.96" incLanes=":B3_5_0 A3B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0"/>
    <junction id=":B3_14_0" type="internal" x="350.96" y="1046.80" incLanes=":B3_8_0 B4B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_15_0" type="internal" x="346.80" y="1049.04" incLanes=":B3_11_0 C3B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0"/>
    <junction id=":B4_12_0" type="internal" x="349.04" y="1403.20" incLanes=":B4_2_0 B3B4_0" intLanes=":B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_10_0 :B4_11_0"/>
    <junction id=":B4_13_0" type="internal" x="353.20" y="1400.96" incLanes=":B4_5_0 A4B4_0" intLanes=":B4_1_0 :B4_2_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_10_0"/>
    <junction id=":B4_14_0" type="internal" x="350.96" y="1396.80" incLanes=":B4_8_0 B5B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_4_0 :B4_5_0 :B4_10_0 :B4_11_0"/>
    <junction id=":B4_15_0" type="internal" x="346.80" y="1399.04" incLanes=":B4_11_0 C4B4_0" intLanes=":B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_7_0 :B4_8_0"/>
    <junction id=":B5_12_0" type="internal" x="349.04" y="1753.20" incLanes=":B5_2_0 B4B5_0" intLanes=":B5_4_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B5_13_0" type="internal" x="353.20" y="1750.96" incLanes=":B5_5_0 A5B5_0" intLanes=":B5_1_0 :B5_2_0 :B5_7_0 :B5_8_0 :B5_9_0 :B5_10_0"/>
    <junction id=":B5_14_0" type="internal" x="350.96" y="1746.80" incLanes=":B5_8_0 B6B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_4_0 :B5_5_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B5_15_0" type="internal" x="346.80" y="1749.04" incLanes=":B5_11_0 C5B5_0" intLanes=":B5_1_0 :B5_2_0 :B5_3_0 :B5_4_0 :B5_7_0 :B5_8_0"/>
    <junction id=":B6_12_0" type="internal" x="349.04" y="2103.20" incLanes=":B6_2_0 B5B6_0" intLanes=":B6_4_0 :B6_5_0 :B6_6_0 :B6_7_0 :B6_10_0 :B6_11_0"/>
    <junction id=":B6_13_0" type="internal" x="353.20" y="2100.96" incLanes=":B6_5_0 A6B6_0" intLanes=":B6_1_0 :B6_2_0 :B6_7_0 :B6_8_0 :B6_9_0 :B6_10_0"/>
    <junction id=":B6_14_0" type="internal" x="350.96" y="2096.80" incLanes=":B6_8_0 B7B6_0" intLanes=":B6_0_0 :B6_1_0 :B6_4_0 :B6_5_0 :B6_10_0 :B6_11_0"/>
    <junction id=":B6_15_0" type="internal" x="346.80" y="2099.04" incLanes=":B6_11_0 C6B6_0" intLanes=":B6_1_0 :B6_2_0 :B6_3_0 :B6_4_0 :B6_7_0 :B6_8_0"/>
    <junction id=":B7_12_0" type="internal" x="349.04" y="2453.20" incLanes=":B7_2_0 B6B7_0" intLanes=":B7_4_0 :B7_5_0 :B7_6_0 :B7_7_0 :B7_10_0 :B7_11_0"/>
    <junction id=":B7_13_0" type="internal" x="353.20" y="2450.96" incLanes=":B7_5_0 A7B7_0" intLanes=":B7_1_0 :B7_2_0 :B7_7_0 :B7_8_0 :B7_9_0 :B7_10_0"/>
    <junction id=":B7_14_0" type="internal" x="350.96" y="2446.80" incLanes=":B7_8_0 B8B7_0" intLanes=":B7_0_0 :B7_1_0 :B7_4_0 :B7_5_0 :B7_10_0 :B7_11_0"/>
    <junction id=":B7_15_0" type="internal" x="346.80" y="2449.04" incLanes=":B7_11_0 C7B7_0" intLanes=":B7_1_0 :B7_2_0 :B7_3_0 :B7_4_0 :B7_7_0 :B7_8_0"/>
    <junction id=":B8_12_0" type="internal" x="349.04" y="2803.20" incLanes=":B8_2_0 B7B8_0" intLanes=":B8_4_0 :B8_5_0 :B8_6_0 :B8_7_0 :B8_10_0 :B8_11_0"/>
    <junction id=":B8_13_0" type="internal" x="353.20" y="2800.96" incLanes=":B8_5_0 A8B8_0" intLanes=":B8_1_0 :B8_2_0 :B8_7_0 :B8_8_0 :B8_9_0 :B8_10_0"/>
    <junction id=":B8_14_0" type="internal" x="350.96" y="2796.80" incLanes=":B8_8_0 B9B8_0" intLanes=":B8_0_0 :B8_1_0 :B8_4_0 :B8_5_0 :B8_10_0 :B8_11_0"/>
    <junction id=":B8_15_0" type="internal" x="346.80" y="2799.04" incLanes=":B8_11_0 C8B8_0" intLanes=":B8_1_0 :B8_2_0 :B8_3_0 :B8_4_0 :B8_7_0 :B8_8_0"/>
    <junction id=":B9_6_0" type="internal" x="353.20" y="3150.96" incLanes=":B9_1_0 A9B9_0" intLanes=":B9_3_0 :B9_4_0 :B9_5_0"/>
    <junction id=":C0_6_0" type="internal" x="696.80" y="-0.96" incLanes=":C0_5_0 D0C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_3_0"/>
    <junction id=":C1_12_0" type="internal" x="699.04" y="353.20" incLanes=":C1_2_0 C0C1_0" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_13_0" type="internal" x="703.20" y="350.96" incLanes=":C1_5_0 B1C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0"/>
    <junction id=":C1_14_0" type="internal" x="700.96" y="346.80" incLanes=":C1_8_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_15_0" type="internal" x="696.80" y="349.04" incLanes=":C1_11_0 D1C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0"/>
    <junction id=":C2_12_0" type="internal" x="699.04" y="703.20" incLanes=":C2_2_0 C1C2_0" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_13_0" type="internal" x="703.20" y="700.96" incLanes=":C2_5_0 B2C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0"/>
    <junction id=":C2_14_0" type="internal" x="700.96" y="696.80" incLanes=":C2_8_0 C3C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_15_0" type="internal" x="696.80" y="699.04" incLanes=":C2_11_0 D2C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0"/>
    <junction id=":C3_12_0" type="internal" x="699.04" y="1053.20" incLanes=":C3_2_0 C2C3_0" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_13_0" type="internal" x="703.20" y="1050.96" incLanes=":C3_5_0 B3C3_0" intLanes=":C3_1_0 :C3_2_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0"/>
    <junction id=":C3_14_0" type="internal" x="700.96" y="1046.80" incLanes=":C3_8_0 C4C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_15_0" type="internal" x="696.80" y="1049.04" incLanes=":C3_11_0 D3C3_0" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0"/>
    <junction id=":C4_12_0" type="internal" x="699.04" y="1403.20" incLanes=":C4_2_0 C3C4_0" intLanes=":C4_4_0 :C4_5_0 :C4_6_0 :C4_7_0 :C4_10_0 :C4_11_0"/>
    <junction id=":C4_13_0" type="internal" x="703.20" y="1400.96" incLanes=":C4_5_0 B4C4_0" intLanes=":C4_1_0 :C4_2_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_10_0"/>
    <junction id=":C4_14_0" type="internal" x="700.96" y="1396.80" incLanes=":C4_8_0 C5C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_4_0 :C4_5_0 :C4_10_0 :C4_11_0"/>
    <junction id=":C4_15_0" type="internal" x="696.80" y="1399.04" incLanes=":C4_11_0 D4C4_0" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_7_0 :C4_8_0"/>
    <junction id=":C5_12_0" type="internal" x="699.04" y="1753.20" incLanes=":C5_2_0 C4C5_0" intLanes=":C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_10_0 :C5_11_0"/>
    <junction id=":C5_13_0" type="internal" x="703.20" y="1750.96" incLanes=":C5_5_0 B5C5_0" intLanes=":C5_1_0 :C5_2_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_10_0"/>
    <junction id=":C5_14_0" type="internal" x="700.96" y="1746.80" incLanes=":C5_8_0 C6C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_4_0 :C5_5_0 :C5_10_0 :C5_11_0"/>
    <junction id=":C5_15_0" type="internal" x="696.80" y="1749.04" incLanes=":C5_11_0 D5C5_0" intLanes=":C5_1_0 :C5_2_0 :C5_3_0 :C5_4_0 :C5_7_0 :C5_8_0"/>
    <junction id=":C6_12_0" type="internal" x="699.04" y="2103.20" incLanes=":C6_2_0 C5C6_0" intLanes=":C6_4_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_10_0 :C6_11_0"/>
    <junction id=":C6_13_0" type="internal" x="703.20" y="2100.96" incLanes=":C6_5_0 B6C6_0" intLanes=":C6_1_0 :C6_2_0 :C6_7_0 :C6_8_0 :C6_9_0 :C6_10_0"/>
    <junction id=":C6_14_0" type="internal" x="700.96" y="2096.80" incLanes=":C6_8_0 C7C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_4_0 :C6_5_0 :C6_10_0 :C6_11_0"/>
    <junction id=":C6_15_0" type="internal" x="696.80" y="2099.04" incLanes=":C6_11_0 D6C6_0" intLanes=":C6_1_0 :C6_2_0 :C6_3_0 :C6_4_0 :C6_7_0 :C6_8_0"/>
    <junction id=":C7_12_0" type="internal" x="699.04" y="2453.20" incLanes=":C7_2_0 C6C7_0" intLanes=":C7_4_0 :C7_5_0 :C7_6_0 :C7_7_0 :C7_10_0 :C7_11_0"/>
    <junction id=":C7_13_0" type="internal" x="703.20" y="2450.96" incLanes=":C7_5_0 B7C7_0" intLanes=":C7_1_0 :C7_2_0 :C7_7_0 :C7_8_0 :C7_9_0 :C7_10_0"/>
    <junction id=":C7_14_0" type="internal" x="700.96" y="2446.80" incLanes=":C7_8_0 C8C7_0" intLanes=":C7_0_0 :C7_1_0 :C7_4_0 :C7_5_0 :C7_10_0 :C7_11_0"/>
    <junction id=":C7_15_0" type="internal" x="696.80" y="2449.04" incLanes=":C7_11_0 D7C7_0" intLanes=":C7_1_0 :C7_2_0 :C7_3_0 :C7_4_0 :C7_7_0 :C7_8_0"/>
    <junction id=":C8_12_0" type="internal" x="699.04" y="2803.20" incLanes=":C8_2_0 C7C8_0" intLanes=":C8_4_0 :C8_5_0 :C8_6_0 :C8_7_0 :C8_10_0 :C8_11_0"/>
    <junction id=":C8_13_0" type="internal" x="703.20" y="2800.96" incLanes=":C8_5_0 B8C8_0" intLanes=":C8_1_0 :C8_2_0 :C8_7_0 :C8_8_0 :C8_9_0 :C8_10_0"/>
    <junction id=":C8_14_0" type="internal" x="700.96" y="2796.80" incLanes=":C8_8_0 C9C8_0" intLanes=":C8_0_0 :C8_1_0 :C8_4_0 :C8_5_0 :C8_10_0 :C8_11_0"/>
    <junction id=":C8_15_0" type="internal" x="696.80" y="2799.04" incLanes=":C8_11_0 D8C8_0" intLanes=":C8_1_0 :C8_2_0 :C8_3_0 :C8_4_0 :C8_7_0 :C8_8_0"/>
    <junction id=":C9_6_0" type="internal" x="703.20" y="3150.96" incLanes=":C9_1_0 B9C9_0" intLanes=":C9_3_0 :C9_4_0 :C9_5_0"/>
    <junction id=":D0_6_0" type="internal" x="1046.80" y="-0.96" incLanes=":D0_5_0 E0D0_0" intLanes=":D0_1_0 :D0_2_0 :D0_3_0"/>
    <junction id=":D1_12_0" type="internal" x="1049.04" y="353.20" incLanes=":D1_2_0 D0D1_0" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_13_0" type="internal" x="1053.20" y="350.96" incLanes=":D1_5_0 C1D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0"/>
    <junction id=":D1_14_0" type="internal" x="1050.96" y="346.80" incLanes=":D1_8_0 D2D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_15_0" type="internal" x="1046.80" y="349.04" incLanes=":D1_11_0 E1D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0"/>
    <junction id=":D2_12_0" type="internal" x="1049.04" y="703.20" incLanes=":D2_2_0 D1D2_0" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_13_0" type="internal" x="1053.20" y="700.96" incLanes=":D2_5_0 C2D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0"/>
    <junction id=":D2_14_0" type="internal" x="1050.96" y="696.80" incLanes=":D2_8_0 D3D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_5_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_15_0" type="internal" x="1046.80" y="699.04" incLanes=":D2_11_0 E2D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0"/>
    <junction id=":D3_12_0" type="internal" x="1049.04" y="1053.20" incLanes=":D3_2_0 D2D3_0" intLanes=":D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_13_0" type="internal" x="1053.20" y="1050.96" incLanes=":D3_5_0 C3D3_0" intLanes=":D3_1_0 :D3_2_0 :D3_7_0 :D3_8_0 :D3_9_0 :D3_10_0"/>
    <junction id=":D3_14_0" type="internal" x="1050.96" y="1046.80" incLanes=":D3_8_0 D4D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_5_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_15_0" type="internal" x="1046.80" y="1049.04" incLanes=":D3_11_0 E3D3_0" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_7_0 :D3_8_0"/>
    <junction id=":D4_12_0" type="internal" x="1049.04" y="1403.20" incLanes=":D4_2_0 D3D4_0" intLanes=":D4_4_0 :D4_5_0 :D4_6_0 :D4_7_0 :D4_10_0 :D4_11_0"/>
    <junction id=":D4_13_0" type="internal" x="1053.20" y="1400.96" incLanes=":D4_5_0 C4D4_0" intLanes=":D4_1_0 :D4_2_0 :D4_7_0 :D4_8_0 :D4_9_0 :D4_10_0"/>
    <junction id=":D4_14_0" type="internal" x="1050.96" y="1396.80" incLanes=":D4_8_0 D5D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_4_0 :D4_5_0 :D4_10_0 :D4_11_0"/>
    <junction id=":D4_15_0" type="internal" x="1046.80" y="1399.04" incLanes=":D4_11_0 E4D4_0" intLanes=":D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_7_0 :D4_8_0"/>
    <junction id=":D5_12_0" type="internal" x="1049.04" y="1753.20" incLanes=":D5_2_0 D4D5_0" intLanes=":D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_10_0 :D5_11_0"/>
    <junction id=":D5_13_0" type="internal" x="1053.20" y="1750.96" incLanes=":D5_5_0 C5D5_0" intLanes=":D5_1_0 :D5_2_0 :D5_7_0 :D5_8_0 :D5_9_0 :D5_10_0"/>
    <junction id=":D5_14_0" type="internal" x="1050.96" y="1746.80" incLanes=":D5_8_0 D6D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_4_0 :D5_5_0 :D5_10_0 :D5_11_0"/>
    <junction id=":D5_15_0" type="internal" x="1046.80" y="1749.04" incLanes=":D5_11_0 E5D5_0" intLanes=":D5_1_0 :D5_2_0 :D5_3_0 :D5_4_0 :D5_7_0 :D5_8_0"/>
    <junction id=":D6_12_0" type="internal" x="1049.04" y="2103.20" incLanes=":D6_2_0 D5D6_0" intLanes=":D6_4_0 :D6_5_0 :D6_6_0 :D6_7_0 :D6_10_0 :D6_11_0"/>
    <junction id=":D6_13_0" type="internal" x="1053.20" y="2100.96" incLanes=":D6_5_0 C6D6_0" intLanes=":D6_1_0 :D6_2_0 :D6_7_0 :D6_8_0 :D6_9_0 :D6_10_0"/>
    <junction id=":D6_14_0" type="internal" x="1050.96" y="2096.80" incLanes=":D6_8_0 D7D6_0" intLanes=":D6_0_0 :D6_1_0 :D6_4_0 :D6_5_0 :D6_10_0 :D6_11_0"/>
    <junction id=":D6_15_0" type="internal" x="1046.80" y="2099.04" incLanes=":D6_11_0 E6D6_0" intLanes=":D6_1_0 :D6_2_0 :D6_3_0 :D6_4_0 :D6_7_0 :D6_8_0"/>
    <junction id=":D7_12_0" type="internal" x="1049.04" y="2453.20" incLanes=":D7_2_0 D6D7_0" intLanes=":D7_4_0 :D7_5_0 :D7_6_0 :D7_7_0 :D7_10_0 :D7_11_0"/>
    <junction id=":D7_13_0" type="internal" x="1053.20" y="2450.96" incLanes=":D7_5_0 C7D7_0" intLanes=":D7_1_0 :D7_2_0 :D7_7_0 :D7_8_0 :D7_9_0 :D7_10_0"/>
    <junction id=":D7_14_0" type="internal" x="1050.96" y="2446.80" incLanes=":D7_8_0 D8D7_0" intLanes=":D7_0_0 :D7_1_0 :D7_4_0 :D7_5_0 :D7_10_0 :D7_11_0"/>
    <junction id=":D7_15_0" type="internal" x="1046.80" y="2449.04" incLanes=":D7_11_0 E7D7_0" intLanes=":D7_1_0 :D7_2_0 :D7_3_0 :D7_4_0 :D7_7_0 :D7_8_0"/>
    <junction id=":D8_12_0" type="internal" x="1049.04" y="2803.20" incLanes=":D8_2_0 D7D8_0" intLanes=":D8_4_0 :D8_5_0 :D8_6_0 :D8_7_0 :D8_10_0 :D8_11_0"/>
    <junction id=":D8_13_0" type="internal" x="1053.20" y="2800.96" incLanes=":D8_5_0 C8D8_0" intLanes=":D8_1_0 :D8_2_0 :D8_7_0 :D8_8_0 :D8_9_0 :D8_10_0"/>
    <junction id=":D8_14_0" type="internal" x="1050.96" y="2796.80" incLanes=":D8_8_0 D9D8_0" intLanes=":D8_0_0 :D8_1_0 :D8_4_0 :D8_5_0 :D8_10_0 :D8_11_0"/>
    <junction id=":D8_15_0" type="internal" x="1046.80" y="2799.04" incLanes=":D8_11_0 E8D8_0" intLanes=":D8_1_0 :D8_2_0 :D8_3_0 :D8_4_0 :D8_7_0 :D8_8_0"/>
    <junction id=":D9_6_0" type="internal" x="1053.20" y="3150.96" incLanes=":D9_1_0 C9D9_0" intLanes=":D9_3_0 :D9_4_0 :D9_5_0"/>
    <junction id=":E0_6_0" type="internal" x="1396.80" y="-0.96" incLanes=":E0_5_0 F0E0_0" intLanes=":E0_1_0 :E0_2_0 :E0_3_0"/>
    <junction id=":E1_12_0" type="internal" x="1399.04" y="353.20" incLanes=":E1_2_0 E0E1_0" intLanes=":E1_4_0 :E1_5_0 :E1_6_0 :E1_7_0 :E1_10_0 :E1_11_0"/>
    <junction id=":E1_13_0" type="internal" x="1403.20" y="350.96" incLanes=":E1_5_0 D1E1_0" intLanes=":E1_1_0 :E1_2_0 :E1_7_0 :E1_8_0 :E1_9_0 :E1_10_0"/>
    <junction id=":E1_14_0" type="internal" x="1400.96" y="346.80" incLanes=":E1_8_0 E2E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_4_0 :E1_5_0 :E1_10_0 :E1_11_0"/>
    <junction id=":E1_15_0" type="internal" x="1396.80" y="349.04" incLanes=":E1_11_0 F1E1_0" intLanes=":E1_1_0 :E1_2_0 :E1_3_0 :E1_4_0 :E1_7_0 :E1_8_0"/>
    <junction id=":E2_12_0" type="internal" x="1399.04" y="703.20" incLanes=":E2_2_0 E1E2_0" intLanes=":E2_4_0 :E2_5_0 :E2_6_0 :E2_7_0 :E2_10_0 :E2_11_0"/>
    <junction id=":E2_13_0" type="internal" x="1403.20" y="700.96" incLanes=":E2_5_0 D2E2_0" intLanes=":E2_1_0 :E2_2_0 :E2_7_0 :E2_8_0 :E2_9_0 :E2_10_0"/>
    <junction id=":E2_14_0" type="internal" x="1400.96" y="696.80" incLanes=":E2_8_0 E3E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_4_0 :E2_5_0 :E2_10_0 :E2_11_0"/>
    <junction id=":E2_15_0" type="internal" x="1396.80" y="699.04" incLanes=":E2_11_0 F2E2_0" intLanes=":E2_1_0 :E2_2_0 :E2_3_0 :E2_4_0 :E2_7_0 :E2_8_0"/>
    <junction id=":E3_12_0" type="internal" x="1399.04" y="1053.20" incLanes=":E3_2_0 E2E3_0" intLanes=":E3_4_0 :E3_5_0 :E3_6_0 :E3_7_0 :E3_10_0 :E3_11_0"/>
    <junction id=":E3_13_0" type="internal" x="1403.20" y="1050.96" incLanes=":E3_5_0 D3E3_0" intLanes=":E3_1_0 :E3_2_0 :E3_7_0 :E3_8_0 :E3_9_0 :E3_10_0"/>
    <junction id=":E3_14_0" type="internal" x="1400.96" y="1046.80" incLanes=":E3_8_0 E4E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_4_0 :E3_5_0 :E3_10_0 :E3_11_0"/>
    <junction id=":E3_15_0" type="internal" x="1396.80" y="1049.04" incLanes=":E3_11_0 F3E3_0" intLanes=":E3_1_0 :E3_2_0 :E3_3_0 :E3_4_0 :E3_7_0 :E3_8_0"/>
    <junction id=":E4_12_0" type="internal" x="1399.04" y="1403.20" incLanes=":E4_2_0 E3E4_0" intLanes=":E4_4_0 :E4_5_0 :E4_6_0 :E4_7_0 :E4_10_0 :E4_11_0"/>
    <junction id=":E4_13_0" type="internal" x="1403.20" y="1400.96" incLanes=":E4_5_0 D4E4_0" intLanes=":E4_1_0 :E4_2_0 :E4_7_0 :E4_8_0 :E4_9_0 :E4_10_0"/>
    <junction id=":E4_14_0" type="internal" x="1400.96" y="1396.80" incLanes=":E4_8_0 E5E4_0" intLanes=":E4_0_0 :E4_1_0 :E4_4_0 :E4_5_0 :E4_10_0 :E4_11_0"/>
    <junction id=":E4_15_0" type="internal" x="1396.80" y="1399.04" incLanes=":E4_11_0 F4E4_0" intLanes=":E4_1_0 :E4_2_0 :E4_3_0 :E4_4_0 :E4_7_0 :E4_8_0"/>
    <junction id=":E5_12_0" type="internal" x="1399.04" y="1753.20" incLanes=":E5_2_0 E4E5_0" intLanes=":E5_4_0 :E5_5_0 :E5_6_0 :E5_7_0 :E5_10_0 :E5_11_0"/>
    <junction id=":E5_13_0" type="internal" x="1403.20" y="1750.96" incLanes=":E5_5_0 D5E5_0" intLanes=":E5_1_0 :E5_2_0 :E5_7_0 :E5_8_0 :E5_9_0 :E5_10_0"/>
    <junction id=":E5_14_0" type="internal" x="1400.96" y="1746.80" incLanes=":E5_8_0 E6E5_0" intLanes=":E5_0_0 :E5_1_0 :E5_4_0 :E5_5_0 :E5_10_0 :E5_11_0"/>
    <junction id=":E5_15_0" type="internal" x="1396.80" y="1749.04" incLanes=":E5_11_0 F5E5_0" intLanes=":E5_1_0 :E5_2_0 :E5_3_0 :E5_4_0 :E5_7_0 :E5_8_0"/>
    <junction id=":E6_12_0" type="internal" x="1399.04" y="2103.20" incLanes=":E6_2_0 E5E6_0" intLanes=":E6_4_0 :E6_5_0 :E6_6_0 :E6_7_0 :E6_10_0 :E6_11_0"/>
    <junction id=":E6_13_0" type="internal" x="1403.20" y="2100.96" incLanes=":E6_5_0 D6E6_0" intLanes=":E6_1_0 :E6_2_0 :E6_7_0 :E6_8_0 :E6_9_0 :E6_10_0"/>
    <junction id=":E6_14_0" type="internal" x="1400.96" y="2096.80" incLanes=":E6_8_0 E7E6_0" intLanes=":E6_0_0 :E6_1_0 :E6_4_0 :E6_5_0 :E6_10_0 :E6_11_0"/>
    <junction id=":E6_15_0" type="internal" x="1396.80" y="2099.04" incLanes=":E6_11_0 F6E6_0" intLanes=":E6_1_0 :E6_2_0 :E6_3_0 :E6_4_0 :E6_7_0 :E6_8_0"/>
    <junction id=":E7_12_0" type="internal" x="1399.04" y="2453.20" incLanes=":E7_2_0 E6E7_0" intLanes=":E7_4_0 :E7_5_0 :E7_6_0 :E7_7_0 :E7_10_0 :E7_11_0"/>
    <junction id=":E7_13_0" type="internal" x="1403.20" y="2450.96" incLanes=":E7_5_0 D7E7_0" intLanes=":E7_1_0 :E7_2_0 :E7_7_0 :E7_8_0 :E7_9_0 :E7_10_0"/>
    <junction id=":E7_14_0" type="internal" x="1400.96" y="2446.80" incLanes=":E7_8_0 E8E7_0" intLanes=":E7_0_0 :E7_1_0 :E7_4_0 :E7_5_0 :E7_10_0 :E7_11_0"/>
    <junction id=":E7_15_0" type="internal" x="1396.80" y="2449.04" incLanes=":E7_11_0 F7E7_0" intLanes=":E7_1_0 :E7_2_0 :E7_3_0 :E7_4_0 :E7_7_0 :E7_8_0"/>
    <junction id=":E8_12_0" type="internal" x="1399.04" y="2803.20" incLanes=":E8_2_0 E7E8_0" intLanes=":E8_4_0 :E8_5_0 :E8_6_0 :E8_7_0 :E8_10_0 :E8_11_0"/>
    <junction id=":E8_13_0" type="internal" x="1403.20" y="2800.96" incLanes=":E8_5_0 D8E8_0" intLanes=":E8_1_0 :E8_2_0 :E8_7_0 :E8_8_0 :E8_9_0 :E8_10_0"/>
    <junction id=":E8_14_0" type="internal" x="1400.96" y="2796.80" incLanes=":E8_8_0 E9E8_0" intLanes=":E8_0_0 :E8_1_0 :E8_4_0 :E8_5_0 :E8_10_0 :E8_11_0"/>
    <junction id=":E8_15_0" type="internal" x="1396.80" y="2799.04" incLanes=":E8_11_0 F8E8_0" intLanes=":E8_1_0 :E8_2_0 :E8_3_0 :E8_4_0 :E8_7_0 :E8_8_0"/>
    <junction id=":E9_6_0" type="internal" x="1403.20" y="3150.96" incLanes=":E9_1_0 D9E9_0" intLanes=":E9_3_0 :E9_4_0 :E9_5_0"/>
    <junction id=":F0_6_0" type="internal" x="1746.80" y="-0.96" incLanes=":F0_5_0 G0F0_0" intLanes=":F0_1_0 :F0_2_0 :F0_3_0"/>
    <junction id=":F1_12_0" type="internal" x="1749.04" y="353.20" incLanes=":F1_2_0 F0F1_0" intLanes=":F1_4_0 :F1_5_0 :F1_6_0 :F1_7_0 :F1_10_0 :F1_11_0"/>
    <junction id=":F1_13_0" type="internal" x="1753.20" y="350.96" incLanes=":F1_5_0 E1F1_0" intLanes=":F1_1_0 :F1_2_0 :F1_7_0 :F1_8_0 :F1_9_0 :F1_10_0"/>
    <junction id=":F1_14_0" type="internal" x="1750.96" y="346.80" incLanes=":F1_8_0 F2F1_0" intLanes=":F1_0_0 :F1_1_0 :F1_4_0 :F1_5_0 :F1_10_0 :F1_11_0"/>
    <junction id=":F1_15_0" type="internal" x="1746.80" y="349.04" incLanes=":F1_11_0 G1F1_0" intLanes=":F1_1_0 :F1_2_0 :F1_3_0 :F1_4_0 :F1_7_0 :F1_8_0"/>
    <junction id=":F2_12_0" type="internal" x="1749.04" y="703.20" incLanes=":F2_2_0 F1F2_0" intLanes=":F2_4_0 :F2_5_0 :F2_6_0 :F2_7_0 :F2_10_0 :F2_11_0"/>
    <junction id=":F2_13_0" type="internal" x="1753.20" y="700.96" incLanes=":F2_5_0 E2F2_0" intLanes=":F2_1_0 :F2_2_0 :F2_7_0 :F2_8_0 :F2_9_0 :F2_10_0"/>
    <junction id=":F2_14_0" type="internal" x="1750.96" y="696.80" incLanes=":F2_8_0 F3F2_0" intLanes=":F2_0_0 :F2_1_0 :F2_4_0 :F2_5_0 :F2_10_0 :F2_11_0"/>
    <junction id=":F2_15_0" type="internal" x="1746.80" y="699.04" incLanes=":F2_11_0 G2F2_0" intLanes=":F2_1_0 :F2_2_0 :F2_3_0 :F2_4_0 :F2_7_0 :F2_8_0"/>
    <junction id=":F3_12_0" type="internal" x="1749.04" y="1053.20" incLanes=":F3_2_0 F2F3_0" intLanes=":F3_4_0 :F3_5_0 :F3_6_0 :F3_7_0 :F3_10_0 :F3_11_0"/>
    <junction id=":F3_13_0" type="internal" x="1753.20" y="1050.96" incLanes=":F3_5_0 E3F3_0" intLanes=":F3_1_0 :F3_2_0 :F3_7_0 :F3_8_0 :F3_9_0 :F3_10_0"/>
    <junction id=":F3_14_0" type="internal" x="1750.96" y="1046.80" incLanes=":F3_8_0 F4F3_0" intLanes=":F3_0_0 :F3_1_0 :F3_4_0 :F3_5_0 :F3_10_0 :F3_11_0"/>
    <junction id=":F3_15_0" type="internal" x="1746.80" y="1049.04" incLanes=":F3_11_0 G3F3_0" intLanes=":F3_1_0 :F3_2_0 :F3_3_0 :F3_4_0 :F3_7_0 :F3_8_0"/>
    <junction id=":F4_12_0" type="internal" x="1749.04" y="1403.20" incLanes=":F4_2_0 F3F4_0" intLanes=":F4_4_0 :F4_5_0 :F4_6_0 :F4_7_0 :F4_10_0 :F4_11_0"/>
    <junction id=":F4_13_0" type="internal" x="1753.20" y="1400.96" incLanes=":F4_5_0 E4F4_0" intLanes=":F4_1_0 :F4_2_0 :F4_7_0 :F4_8_0 :F4_9_0 :F4_10_0"/>
    <junction id=":F4_14_0" type="internal" x="1750.96" y="1396.80" incLanes=":F4_8_0 F5F4_0" intLanes=":F4_0_0 :F4_1_0 :F4_4_0 :F4_5_0 :F4_10_0 :F4_11_0"/>
    <junction id=":F4_15_0" type="internal" x="1746.80" y="1399.04" incLanes=":F4_11_0 G4F4_0" intLanes=":F4_1_0 :F4_2_0 :F4_3_0 :F4_4_0 :F4_7_0 :F4_8_0"/>
    <junction id=":F5_12_0" type="internal" x="1749.04" y="1753.20" incLanes=":F5_2_0 F4F5_0" intLanes=":F5_4_0 :F5_5_0 :F5_6_0 :F5_7_0 :F5_10_0 :F5_11_0"/>
    <junction id=":F5_13_0" type="internal" x="1753.20" y="1750.96" incLanes=":F5_5_0 E5F5_0" intLanes=":F5_1_0 :F5_2_0 :F5_7_0 :F5_8_0 :F5_9_0 :F5_10_0"/>
    <junction id=":F5_14_0" type="internal" x="1750.96" y="1746.80" incLanes=":F5_8_0 F6F5_0" intLanes=":F5_0_0 :F5_1_0 :F5_4_0 :F5_5_0 :F5_10_0 :F5_11_0"/>
    <junction id=":F5_15_0" type="internal" x="1746.80" y="1749.04" incLanes=":F5_11_0 G5F5_0" intLanes=":F5_1_0 :F5_2_0 :F5_3_0 :F5_4_0 :F5_7_0 :F5_8_0"/>
    <junction id=":F6_12_0" type="internal" x="1749.04" y="2103.20" incLanes=":F6_2_0 F5F6_0" intLanes=":F6_4_0 :F6_5_0 :F6_6_0 :F6_7_0 :F6_10_0 :F6_11_0"/>
    <junction id=":F6_13_0" type="internal" x="1753.20" y="2100.96" incLanes=":F6_5_0 E6F6_0" intLanes=":F6_1_0 :F6_2_0 :F6_7_0 :F6_8_0 :F6_9_0 :F6_10_0"/>
    <junction id=":F6_14_0" type="internal" x="1750.96" y="2096.80" incLanes=":F6_8_0 F7F6_0" intLanes=":F6_0_0 :F6_1_0 :F6_4_0 :F6_5_0 :F6_10_0 :F6_11_0"/>
    <junction id=":F6_15_0" type="internal" x="1746.80" y="2099.04" incLanes=":F6_11_0 G6F6_0" intLanes=":F6_1_0 :F6_2_0 :F6_3_0 :F6_4_0 :F6_7_0 :F6_8_0"/>
    <junction id=":F7_12_0" type="internal" x="1749.04" y="2453.20" incLanes=":F7_2_0 F6F7_0" intLanes=":F7_4_0 :F7_5_0 :F7_6_0 :F7_7_0 :F7_10_0 :F7_11_0"/>
    <junction id=":F7_13_0" type="internal" x="1753.20" y="2450.96" incLanes=":F7_5_0 E7F7_0" intLanes=":F7_1_0 :F7_2_0 :F7_7_0 :F7_8_0 :F7_9_0 :F7_10_0"/>
    <junction id=":F7_14_0" type="internal" x="1750.96" y="2446.80" incLanes=":F7_8_0 F8F7_0" intLanes=":F7_0_0 :F7_1_0 :F7_4_0 :F7_5_0 :F7_10_0 :F7_11_0"/>
    <junction id=":F7_15_0" type="internal" x="1746.80" y="2449.04" incLanes=":F7_11_0 G7F7_0" intLanes=":F7_1_0 :F7_2_0 :F7_3_0 :F7_4_0 :F7_7_0 :F7_8_0"/>
    <junction id=":F8_12_0" type="internal" x="1749.04" y="2803.20" incLanes=":F8_2_0 F7F8_0" intLanes=":F8_4_0 :F8_5_0 :F8_6_0 :F8_7_0 :F8_10_0 :F8_11_0"/>
    <junction id=":F8_13_0" type="internal" x="1753.20" y="2800.96" incLanes=":F8_5_0 E8F8_0" intLanes=":F8_1_0 :F8_2_0 :F8_7_0 :F8_8_0 :F8_9_0 :F8_10_0"/>
    <junction id=":F8_14_0" type="internal" x="1750.96" y="2796.80" incLanes=":F8_8_0 F9F8_0" intLanes=":F8_0_0 :F8_1_0 :F8_4_0 :F8_5_0 :F8_10_0 :F8_11_0"/>
    <junction id=":F8_15_0" type="internal" x="1746.80" y="2799.04" incLanes=":F8_11_0 G8F8_0" intLanes=":F8_1_0 :F8_2_0 :F8_3_0 :F8_4_0 :F8_7_0 :F8_8_0"/>
    <junction id=":F9_6_0" type="internal" x="1753.20" y="3150.96" incLanes=":F9_1_0 E9F9_0" intLanes=":F9_3_0 :F9_4_0 :F9_5_0"/>
    <junction id=":G0_6_0" type="internal" x="2096.80" y="-0.96" incLanes=":G0_5_0 H0G0_0" intLanes=":G0_1_0 :G0_2_0 :G0_3_0"/>
    <junction id=":G1_12_0" type="internal" x="2099.04" y="353.20" incLanes=":G1_2_0 G0G1_0" intLanes=":G1_4_0 :G1_5_0 :G1_6_0 :G1_7_0 :G1_10_0 :G1_11_0"/>
    <junction id=":G1_13_0" type="internal" x="2103.20" y="350.96" incLanes=":G1_5_0 F1G1_0" intLanes=":G1_1_0 :G1_2_0 :G1_7_0 :G1_8_0 :G1_9_0 :G1_10_0"/>
    <junction id=":G1_14_0" type="internal" x="2100.96" y="346.80" incLanes=":G1_8_0 G2G1_0" intLanes=":G1_0_0 :G1_1_0 :G1_4_0 :G1_5_0 :G1_10_0 :G1_11_0"/>
    <junction id=":G1_15_0" type="internal" x="2096.80" y="349.04" incLanes=":G1_11_0 H1G1_0" intLanes=":G1_1_0 :G1_2_0 :G1_3_0 :G1_4_0 :G1_7_0 :G1_8_0"/>
    <junction id=":G2_12_0" type="internal" x="2099.04" y="703.20" incLanes=":G2_2_0 G1G2_0" intLanes=":G2_4_0 :G2_5_0 :G2_6_0 :G2_7_0 :G2_10_0 :G2_11_0"/>
    <junction id=":G2_13_0" type="internal" x="2103.20" y="700.96" incLanes=":G2_5_0 F2G2_0" intLanes=":G2_1_0 :G2_2_0 :G2_7_0 :G2_8_0 :G2_9_0 :G2_10_0"/>
    <junction id=":G2_14_0" type="internal" x="2100.96" y="696.80" incLanes=":G2_8_0 G3G2_0" intLanes=":G2_0_0 :G2_1_0 :G2_4_0 :G2_5_0 :G2_10_0 :G2_11_0"/>
    <junction id=":G2_15_0" type="internal" x="2096.80" y="699.04" incLanes=":G2_11_0 H2G2_0" intLanes=":G2_1_0 :G2_2_0 :G2_3_0 :G2_4_0 :G2_7_0 :G2_8_0"/>
    <junction id=":G3_12_0" type="internal" x="2099.04" y="1053.20" incLanes=":G3_2_0 G2G3_0" intLanes=":G3_4_0 :G3_5_0 :G3_6_0 :G3_7_0 :G3_10_0 :G3_11_0"/>
    <junction id=":G3_13_0" type="internal" x="2103.20" y="1050.96" incLanes=":G3_5_0 F3G3_0" intLanes=":G3_1_0 :G3_2_0 :G3_7_0 :G3_8_0 :G3_9_0 :G3_10_0"/>
    <junction id=":G3_14_0" type="internal" x="2100.96" y="1046.80" incLanes=":G3_8_0 G4G3_0" intLanes=":G3_0_0 :G3_1_0 :G3_4_0 :G3_5_0 :G3_10_0 :G3_11_0"/>
    <junction id=":G3_15_0" type="internal" x="2096.80" y="1049.04" incLanes=":G3_11_0 H3G3_0" intLanes=":G3_1_0 :G3_2_0 :G3_3_0 :G3_4_0 :G3_7_0 :G3_8_0"/>
    <junction id=":G4_12_0" type="internal" x="2099.04" y="1403.20" incLanes=":G4_2_0 G3G4_0" intLanes=":G4_4_0 :G4_5_0 :G4_6_0 :G4_7_0 :G4_10_0 :G4_11_0"/>
    <junction id=":G4_13_0" type="internal" x="2103.20" y="1400.96" incLanes=":G4_5_0 F4G4_0" intLanes=":G4_1_0 :G4_2_0 :G4_7_0 :G4_8_0 :G4_9_0 :G4_10_0"/>
    <junction id=":G4_14_0" type="internal" x="2100.96" y="1396.80" incLanes=":G4_8_0 G5G4_0" intLanes=":G4_0_0 :G4_1_0 :G4_4_0 :G4_5_0 :G4_10_0 :G4_11_0"/>
    <junction id=":G4_15_0" type="internal" x="2096.80" y="1399.04" incLanes=":G4_11_0 H4G4_0" intLanes=":G4_1_0 :G4_2_0 :G4_3_0 :G4_4_0 :G4_7_0 :G4_8_0"/>
    <junction id=":G5_12_0" type="internal" x="2099.04" y="1753.20" incLanes=":G5_2_0 G4G5_0" intLanes=":G5_4_0 :G5_5_0 :G5_6_0 :G5_7_0 :G5_10_0 :G5_11_0"/>
    <junction id=":G5_13_0" type="internal" x="2103.20" y="1750.96" incLanes=":G5_5_0 F5G5_0" intLanes=":G5_1_0 :G5_2_0 :G5_7_0 :G5_8_0 :G5_9_0 :G5_10_0"/>
    <junction id=":G5_14_0" type="internal" x="2100.96" y="1746.80" incLanes=":G5_8_0 G6G5_0" intLanes=":G5_0_0 :G5_1_0 :G5_4_0 :G5_5_0 :G5_10_0 :G5_11_0"/>
    <junction id=":G5_15_0" type="internal" x="2096.80" y="1749.04" incLanes=":G5_11_0 H5G5_0" intLanes=":G5_1_0 :G5_2_0 :G5_3_0 :G5_4_0 :G5_7_0 :G5_8_0"/>
    <junction id=":G6_12_0" type="internal" x="2099.04" y="2103.20" incLanes=":G6_2_0 G5G6_0" intLanes=":G6_4_0 :G6_5_0 :G6_6_0 :G6_7_0 :G6_10_0 :G6_11_0"/>
    <junction id=":G6_13_0" type="internal" x="2103.20" y="2100.96" incLanes=":G6_5_0 F6G6_0" intLanes=":G6_1_0 :G6_2_0 :G6_7_0 :G6_8_0 :G6_9_0 :G6_10_0"/>
    <junction id=":G6_14_0" type="internal" x="2100.96" y="2096.80" incLanes=":G6_8_0 G7G6_0" intLanes=":G6_0_0 :G6_1_0 :G6_4_0 :G6_5_0 :G6_10_0 :G6_11_0"/>
    <junction id=":G6_15_0" type="internal" x="2096.80" y="2099.04" incLanes=":G6_11_0 H6G6_0" intLanes=":G6_1_0 :G6_2_0 :G6_3_0 :G6_4_0 :G6_7_0 :G6_8_0"/>
    <junction id=":G7_12_0" type="internal" x="2099.04" y="2453.20" incLanes=":G7_2_0 G6G7_0" intLanes=":G7_4_0 :G7_5_0 :G7_6_0 :G7_7_0 :G7_10_0 :G7_11_0"/>
    <junction id=":G7_13_0" type="internal" x="2103.20" y="2450.96" incLanes=":G7_5_0 F7G7_0" intLanes=":G7_1_0 :G7_2_0 :G7_7_0 :G7_8_0 :G7_9_0 :G7_10_0"/>
    <junction id=":G7_14_0" type="internal" x="2100.96" y="2446.80" incLanes=":G7_8_0 G8G7_0" intLanes=":G7_0_0 :G7_1_0 :G7_4_0 :G7_5_0 :G7_10_0 :G7_11_0"/>
    <junction id=":G7_15_0" type="internal" x="2096.80" y="2449.04" incLanes=":G7_11_0 H7G7_0" intLanes=":G7_1_0 :G7_2_0 :G7_3_0 :G7_4_0 :G7_7_0 :G7_8_0"/>
    <junction id=":G8_12_0" type="internal" x="2099.04" y="2803.20" incLanes=":G8_2_0 G7G8_0" intLanes=":G8_4_0 :G8_5_0 :G8_6_0 :G8_7_0 :G8_10_0 :G8_11_0"/>
    <junction id=":G8_13_0" type="internal" x="2103.20" y="2800.96" incLanes=":G8_5_0 F8G8_0" intLanes=":G8_1_0 :G8_2_0 :G8_7_0 :G8_8_0 :G8_9_0 :G8_10_0"/>
    <junction id=":G8_14_0" type="internal" x="2100.96" y="2796.80" incLanes=":G8_8_0 G9G8_0" intLanes=":G8_0_0 :G8_1_0 :G8_4_0 :G8_5_0 :G8_10_0 :G8_11_0"/>
    <junction id=":G8_15_0" type="internal" x="2096.80" y="2799.04" incLanes=":G8_11_0 H8G8_0" intLanes=":G8_1_0 :G8_2_0 :G8_3_0 :G8_4_0 :G8_7_0 :G8_8_0"/>
    <junction id=":G9_6_0" type="internal" x="2103.20" y="3150.96" incLanes=":G9_1_0 F9G9_0" intLanes=":G9_3_0 :G9_4_0 :G9_5_0"/>
    <junction id=":H0_6_0" type="internal" x="2446.80" y="-0.96" incLanes=":H0_5_0 I0H0_0" intLanes=":H0_1_0 :H0_2_0 :H0_3_0"/>
    <junction id=":H1_12_0" type="internal" x="2449.04" y="353.20" incLanes=":H1_2_0 H0H1_0" intLanes=":H1_4_0 :H1_5_0 :H1_6_0 :H1_7_0 :H1_10_0 :H1_11_0"/>
    <junction id=":H1_13_0" type="internal" x="2453.20" y="350.96" incLanes=":H1_5_0 G1H1_0" intLanes=":H1_1_0 :H1_2_0 :H1_7_0 :H1_8_0 :H1_9_0 :H1_10_0"/>
    <junction id=":H1_14_0" type="internal" x="2450.96" y="346.80" incLanes=":H1_8_0 H2H1_0" intLanes=":H1_0_0 :H1_1_0 :H1_4_0 :H1_5_0 :H1_10_0 :H1_11_0"/>
    <junction id=":H1_15_0" type="internal" x="2446.80" y="349.04" incLanes=":H1_11_0 I1H1_0" intLanes=":H1_1_0 :H1_2_0 :H1_3_0 :H1_4_0 :H1_7_0 :H1_8_0"/>
    <junction id=":H2_12_0" type="internal" x="2449.04" y="703.20" incLanes=":H2_2_0 H1H2_0" intLanes=":H2_4_0 :H2_5_0 :H2_6_0 :H2_7_0 :H2_10_0 :H2_11_0"/>
    <junction id=":H2_13_0" type="internal" x="2453.20" y="700.96" incLanes=":H2_5_0 G2H2_0" intLanes=":H2_1_0 :H2_2_0 :H2_7_0 :H2_8_0 :H2_9_0 :H2_10_0"/>
    <junction id=":H2_14_0" type="internal" x="2450.96" y="696.80" incLanes=":H2_8_0 H3H2_0" intLanes=":H2_0_0 :H2_1_0 :H2_4_0 :H2_5_0 :H2_10_0 :H2_11_0"/>
    <junction id=":H2_15_0" type="internal" x="2446.80" y="699.04" incLanes=":H2_11_0 I2H2_0" intLanes=":H2_1_0 :H2_2_0 :H2_3_0 :H2_4_0 :H2_7_0 :H2_8_0"/>
    <junction id=":H3_12_0" type="internal" x="2449.04" y="1053.20" incLanes=":H3_2_0 H2H3_0" intLanes=":H3_4_0 :H3_5_0 :H3_6_0 :H3_7_0 :H3_10_0 :H3_11_0"/>
    <junction id=":H3_13_0" type="internal" x="2453.20" y="1050.96" incLanes=":H3_5_0 G3H3_0" intLanes=":H3_1_0 :H3_2_0 :H3_7_0 :H3_8_0 :H3_9_0 :H3_10_0"/>
    <junction id=":H3_14_0" type="internal" x="2450.96" y="1046.80" incLanes=":H3_8_0 H4H3_0" intLanes=":H3_0_0 :H3_1_0 :H3_4_0 :H3_5_0 :H3_10_0 :H3_11_0"/>
    <junction id=":H3_15_0" type="internal" x="2446.80" y="1049.04" incLanes=":H3_11_0 I3H3_0" intLanes=":H3_1_0 :H3_2_0 :H3_3_0 :H3_4_0 :H3_7_0 :H3_8_0"/>
    <junction id=":H4_12_0" type="internal" x="2449.04" y="1403.20" incLanes=":H4_2_0 H3H4_0" intLanes=":H4_4_0 :H4_5_0 :H4_6_0 :H4_7_0 :H4_10_0 :H4_11_0"/>
    <junction id=":H4_13_0" type="internal" x="2453.20" y="1400.96" incLanes=":H4_5_0 G4H4_0" intLanes=":H4_1_0 :H4_2_0 :H4_7_0 :H4_8_0 :H4_9_0 :H4_10_0"/>
    <junction id=":H4_14_0" type="internal" x="2450.96" y="1396.80" incLanes=":H4_8_0 H5H4_0" intLanes=":H4_0_0 :H4_1_0 :H4_4_0 :H4_5_0 :H4_10_0 :H4_11_0"/>
    <junction id=":H4_15_0" type="internal" x="2446.80" y="1399.04" incLanes=":H4_11_0 I4H4_0" intLanes=":H4_1_0 :H4_2_0 :H4_3_0 :H4_4_0 :H4_7_0 :H4_8_0"/>
    <junction id=":H5_12_0" type="internal" x="2449.04" y="1753.20" incLanes=":H5_2_0 H4H5_0" intLanes=":H5_4_0 :H5_5_0 :H5_6_0 :H5_7_0 :H5_10_0 :H5_11_0"/>
    <junction id=":H5_13_0" type="internal" x="2453.20" y="1750.96" incLanes=":H5_5_0 G5H5_0" intLanes=":H5_1_0 :H5_2_0 :H5_7_0 :H5_8_0 :H5_9_0 :H5_10_0"/>
    <junction id=":H5_14_0" type="internal" x="2450.96" y="1746.80" incLanes=":H5_8_0 H6H5_0" intLanes=":H5_0_0 :H5_1_0 :H5_4_0 :H5_5_0 :H5_10_0 :H5_11_0"/>
    <junction id=":H5_15_0" type="internal" x="2446.80" y="1749.04" incLanes=":H5_11_0 I5H5_0" intLanes=":H5_1_0 :H5_2_0 :H5_3_0 :H5_4_0 :H5_7_0 :H5_8_0"/>
    <junction id=":H6_12_0" type="internal" x="2449.04" y="2103.20" incLanes=":H6_2_0 H5H6_0" intLanes=":H6_4_0 :H6_5_0 :H6_6_0 :H6_7_0 :H6_10_0 :H6_11_0"/>
    <junction id=":H6_13_0" type="internal" x="2453.20" y="2100.96" incLanes=":H6_5_0 G6H6_0" intLanes=":H6_1_0 :H6_2_0 :H6_7_0 :H6_8_0 :H6_9_0 :H6_10_0"/>
    <junction id=":H6_14_0" type="internal" x="2450.96" y="2096.80" incLanes=":H6_8_0 H7H6_0" intLanes=":H6_0_0 :H6_1_0 :H6_4_0 :H6_5_0 :H6_10_0 :H6_11_0"/>
    <junction id=":H6_15_0" type="internal" x="2446.80" y="2099.04" incLanes=":H6_11_0 I6H6_0" intLanes=":H6_1_0 :H6_2_0 :H6_3_0 :H6_4_0 :H6_7_0 :H6_8_0"/>
    <junction id=":H7_12_0" type="internal" x="2449.04" y="2453.20" incLanes=":H7_2_0 H6H7_0" intLanes=":H7_4_0 :H7_5_0 :H7_6_0 :H7_7_0 :H7_10_0 :H7_11_0"/>
    <junction id=":H7_13_0" type="internal" x="2453.20" y="2450.96" incLanes=":H7_5_0 G7H7_0" intLanes=":H7_1_0 :H7_2_0 :H7_7_0 :H7_8_0 :H7_9_0 :H7_10_0"/>
    <junction id=":H7_14_0" type="internal" x="2450.96" y="2446.80" incLanes=":H7_8_0 H8H7_0" intLanes=":H7_0_0 :H7_1_0 :H7_4_0 :H7_5_0 :H7_10_0 :H7_11_0"/>
    <junction id=":H7_15_0" type="internal" x="2446.80" y="2449.04" incLanes=":H7_11_0 I7H7_0" intLanes=":H7_1_0 :H7_2_0 :H7_3_0 :H7_4_0 :H7_7_0 :H7_8_0"/>
    <junction id=":H8_12_0" type="internal" x="2449.04" y="2803.20" incLanes=":H8_2_0 H7H8_0" intLanes=":H8_4_0 :H8_5_0 :H8_6_0 :H8_7_0 :H8_10_0 :H8_11_0"/>
    <junction id=":H8_13_0" type="internal" x="2453.20" y="2800.96" incLanes=":H8_5_0 G8H8_0" intLanes=":H8_1_0 :H8_2_0 :H8_7_0 :H8_8_0 :H8_9_0 :H8_10_0"/>
    <junction id=":H8_14_0" type="internal" x="2450.96" y="2796.80" incLanes=":H8_8_0 H9H8_0" intLanes=":H8_0_0 :H8_1_0 :H8_4_0 :H8_5_0 :H8_10_0 :H8_11_0"/>
    <junction id=":H8_15_0" type="internal" x="2446.80" y="2799.04" incLanes=":H8_11_0 I8H8_0" intLanes=":H8_1_0 :H8_2_0 :H8_3_0 :H8_4_0 :H8_7_0 :H8_8_0"/>
    <junction id=":H9_6_0" type="internal" x="2453.20" y="3150.96" incLanes=":H9_1_0 G9H9_0" intLanes=":H9_3_0 :H9_4_0 :H9_5_0"/>
    <junction id=":I0_6_0" type="internal" x="2796.80" y="-0.96" incLanes=":I0_5_0 J0I0_0" intLanes=":I0_1_0 :I0_2_0 :I0_3_0"/>
    <junction id=":I1_12_0" type="internal" x="2799.04" y="353.20" incLanes=":I1_2_0 I0I1_0" intLanes=":I1_4_0 :I1_5_0 :I1_6_0 :I1_7_0 :I1_10_0 :I1_11_0"/>
    <junction id=":I1_13_0" type="internal" x="2803.20" y="350.96" incLanes=":I1_5_0 H1I1_0" intLanes=":I1_1_0 :I1_2_0 :I1_7_0 :I1_8_0 :I1_9_0 :I1_10_0"/>
    <junction id=":I1_14_0" type="internal" x="2800.96" y="346.80" incLanes=":I1_8_0 I2I1_0" intLanes=":I1_0_0 :I1_1_0 :I1_4_0 :I1_5_0 :I1_10_0 :I1_11_0"/>
    <junction id=":I1_15_0" type="internal" x="2796.80" y="349.04" incLanes=":I1_11_0 J1I1_0" intLanes=":I1_1_0 :I1_2_0 :I1_3_0 :I1_4_0 :I1_7_0 :I1_8_0"/>
    <junction id=":I2_12_0" type="internal" x="2799.04" y="703.20" incLanes=":I2_2_0 I1I2_0" intLanes=":I2_4_0 :I2_5_0 :I2_6_0 :I2_7_0 :I2_10_0 :I2_11_0"/>
    <junction id=":I2_13_0" type="internal" x="2803.20" y="700.96" incLanes=":I2_5_0 H2I2_0" intLanes=":I2_1_0 :I2_2_0 :I2_7_0 :I2_8_0 :I2_9_0 :I2_10_0"/>
    <junction id=":I2_14_0" type="internal" x="2800.96" y="696.80" incLanes=":I2_8_0 I3I2_0" intLanes=":I2_0_0 :I2_1_0 :I2_4_0 :I2_5_0 :I2_10_0 :I2_11_0"/>
    <junction id=":I2_15_0" type="internal" x="2796.80" y="699.04" incLanes=":I2_11_0 J2I2_0" intLanes=":I2_1_0 :I2_2_0 :I2_3_0 :I2_4_0 :I2_7_0 :I2_8_0"/>
    <junction id=":I3_12_0" type="internal" x="2799.04" y="1053.20" incLanes=":I3_2_0 I2I3_0" intLanes=":I3_4_0 :I3_5_0 :I3_6_0 :I3_7_0 :I3_10_0 :I3_11_0"/>
    <junction id=":I3_13_0" type="internal" x="2803.20" y="1050.96" incLanes=":I3_5_0 H3I3_0" intLanes=":I3_1_0 :I3_2_0 :I3_7_0 :I3_8_0 :I3_9_0 :I3_10_0"/>
    <junction id=":I3_14_0" type="internal" x="2800.96" y="1046.80" incLanes=":I3_8_0 I4I3_0" intLanes=":I3_0_0 :I3_1_0 :I3_4_0 :I3_5_0 :I3_10_0 :I3_11_0"/>
    <junction id=":I3_15_0" type="internal" x="2796.80" y="1049.04" incLanes=":I3_11_0 J3I3_0" intLanes=":I3_1_0 :I3_2_0 :I3_3_0 :I3_4_0 :I3_7_0 :I3_8_0"/>
    <junction id=":I4_12_0" type="internal" x="2799.04" y="1403.20" incLanes=":I4_2_0 I3I4_0" intLanes=":I4_4_0 :I4_5_0 :I4_6_0 :I4_7_0 :I4_10_0 :I4_11_0"/>
    <junction id=":I4_13_0" type="internal" x="2803.20" y="1400.96" incLanes=":I4_5_0 H4I4_0" intLanes=":I4_1_0 :I4_2_0 :I4_7_0 :I4_8_0 :I4_9_0 :I4_10_0"/>
    <junction id=":I4_14_0" type="internal" x="2800.96" y="1396.80" incLanes=":I4_8_0 I5I4_0" intLanes=":I4_0_0 :I4_1_0 :I4_4_0 :I4_5_0 :I4_10_0 :I4_11_0"/>
    <junction id=":I4_15_0" type="internal" x="2796.80" y="1399.04" incLanes=":I4_11_0 J4I4_0" intLanes=":I4_1_0 :I4_2_0 :I4_3_0 :I4_4_0 :I4_7_0 :I4_8_0"/>
    <junction id=":I5_12_0" type="internal" x="2799.04" y="1753.20" incLanes=":I5_2_0 I4I5_0" intLanes=":I5_4_0 :I5_5_0 :I5_6_0 :I5_7_0 :I5_10_0 :I5_11_0"/>
    <junction id=":I5_13_0" type="internal" x="2803.20" y="1750.96" incLanes=":I5_5_0 H5I5_0" intLanes=":I5_1_0 :I5_2_0 :I5_7_0 :I5_8_0 :I5_9_0 :I5_10_0"/>
    <junction id=":I5_14_0" type="internal" x="2800.96" y="1746.80" incLanes=":I5_8_0 I6I5_0" intLanes=":I5_0_0 :I5_1_0 :I5_4_0 :I5_5_0 :I5_10_0 :I5_11_0"/>
    <junction id=":I5_15_0" type="internal" x="2796.80" y="1749.04" incLanes=":I5_11_0 J5I5_0" intLanes=":I5_1_0 :I5_2_0 :I5_3_0 :I5_4_0 :I5_7_0 :I5_8_0"/>
    <junction id=":I6_12_0" type="internal" x="2799.04" y="2103.20" incLanes=":I6_2_0 I5I6_0" intLanes=":I6_4_0 :I6_5_0 :I6_6_0 :I6_7_0 :I6_10_0 :I6_11_0"/>
    <junction id=":I6_13_0" type="internal" x="2803.20" y="2100.96" incLanes=":I6_5_0 H6I6_0" intLanes=":I6_1_0 :I6_2_0 :I6_7_0 :I6_8_0 :I6_9_0 :I6_10_0"/>
    <junction id=":I6_14_0" type="internal" x="2800.96" y="2096.80" incLanes=":I6_8_0 I7I6_0" intLanes=":I6_0_0 :I6_1_0 :I6_4_0 :I6_5_0 :I6_10_0 :I6_11_0"/>
    <junction id=":I6_15_0" type="internal" x="2796.80" y="2099.04" incLanes=":I6_11_0 J6I6_0" intLanes=":I6_1_0 :I6_2_0 :I6_3_0 :I6_4_0 :I6_7_0 :I6_8_0"/>
    <junction id=":I7_12_0" type="internal" x="2799.04" y="2453.20" incLanes=":I7_2_0 I6I7_0" intLanes=":I7_4_0 :I7_5_0 :I7_6_0 :I7_7_0 :I7_10_0 :I7_11_0"/>
    <junction id=":I7_13_0" type="internal" x="2803.20" y="2450.96" incLanes=":I7_5_0 H7I7_0" intLanes=":I7_1_0 :I7_2_0 :I7_7_0 :I7_8_0 :I7_9_0 :I7_10_0"/>
    <junction id=":I7_14_0" type="internal" x="2800.96" y="2446.80" incLanes=":I7_8_0 I8I7_0" intLanes=":I7_0_0 :I7_1_0 :I7_4_0 :I7_5_0 :I7_10_0 :I7_11_0"/>
    <junction id=":I7_15_0" type="internal" x="2796.80" y="2449.04" incLanes=":I7_11_0 J7I7_0" intLanes=":I7_1_0 :I7_2_0 :I7_3_0 :I7_4_0 :I7_7_0 :I7_8_0"/>
    <junction id=":I8_12_0" type="internal" x="2799.04" y="2803.20" incLanes=":I8_2_0 I7I8_0" intLanes=":I8_4_0 :I8_5_0 :I8_6_0 :I8_7_0 :I8_10_0 :I8_11_0"/>
    <junction id=":I8_13_0" type="internal" x="2803.20" y="2800.96" incLanes=":I8_5_0 H8I8_0" intLanes=":I8_1_0 :I8_2_0 :I8_7_0 :I8_8_0 :I8_9_0 :I8_10_0"/>
    <junction id=":I8_14_0" type="internal" x="2800.96" y="2796.80" incLanes=":I8_8_0 I9I8_0" intLanes=":I8_0_0 :I8_1_0 :I8_4_0 :I8_5_0 :I8_10_0 :I8_11_0"/>
    <junction id=":I8_15_0" type="internal" x="2796.80" y="2799.04" incLanes=":I8_11_0 J8I8_0" intLanes=":I8_1_0 :I8_2_0 :I8_3_0 :I8_4_0 :I8_7_0 :I8_8_0"/>
    <junction id=":I9_6_0" type="internal" x="2803.20" y="3150.96" incLanes=":I9_1_0 H9I9_0" intLanes=":I9_3_0 :I9_4_0 :I9_5_0"/>
    <junction id=":J1_6_0" type="internal" x="3150.96" y="346.80" incLanes=":J1_3_0 J2J1_0" intLanes=":J1_0_0 :J1_1_0 :J1_5_0"/>
    <junction id=":J2_6_0" type="internal" x="3150.96" y="696.80" incLanes=":J2_3_0 J3J2_0" intLanes=":J2_0_0 :J2_1_0 :J2_5_0"/>
    <junction id=":J3_6_0" type="internal" x="3150.96" y="1046.80" incLanes=":J3_3_0 J4J3_0" intLanes=":J3_0_0 :J3_1_0 :J3_5_0"/>
    <junction id=":J4_6_0" type="internal" x="3150.96" y="1396.80" incLanes=":J4_3_0 J5J4_0" intLanes=":J4_0_0 :J4_1_0 :J4_5_0"/>
    <junction id=":J5_6_0" type="internal" x="3150.96" y="1746.80" incLanes=":J5_3_0 J6J5_0" intLanes=":J5_0_0 :J5_1_0 :J5_5_0"/>
    <junction id=":J6_6_0" type="internal" x="3150.96" y="2096.80" incLanes=":J6_3_0 J7J6_0" intLanes=":J6_0_0 :J6_1_0 :J6_5_0"/>
    <junction id=":J7_6_0" type="internal" x="3150.96" y="2446.80" incLanes=":J7_3_0 J8J7_0" intLanes=":J7_0_0 :J7_1_0 :J7_5_0"/>
    <junction id=":J8_6_0" type="internal" x="3150.96" y="2796.80" incLanes=":J8_3_0 J9J8_0" intLanes=":J8_0_0 :J8_1_0 :J8_5_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="O"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="l" state="O"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="O"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_4_0" tl="A3" linkIndex="4" dir="r" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_5_0" tl="A3" linkIndex="5" dir="s" state="O"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_4_0" tl="A4" linkIndex="4" dir="r" state="O"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0" via=":A4_5_0" tl="A4" linkIndex="5" dir="s" state="O"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="s" state="O"/>
    <connection from="A4A3" to="A3B3" fromLane="0" toLane="0" via=":A3_1_0" tl="A3" linkIndex="1" dir="l" state="o"/>
    <connection from="A4A5" to="A5B5" fromLane="0" toLane="0" via=":A5_4_0" tl="A5" linkIndex="4" dir="r" state="O"/>
    <connection from="A4A5" to="A5A6" fromLane="0" toLane="0" via=":A5_5_0" tl="A5" linkIndex="5" dir="s" state="O"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_9_0" tl="B4" linkIndex="9" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="s" state="o"/>
    <connection from="A4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="A5A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="s" state="O"/>
    <connection from="A5A4" to="A4B4" fromLane="0" toLane="0" via=":A4_1_0" tl="A4" linkIndex="1" dir="l" state="o"/>
    <connection from="A5A6" to="A6B6" fromLane="0" toLane="0" via=":A6_4_0" tl="A6" linkIndex="4" dir="r" state="O"/>
    <connection from="A5A6" to="A6A7" fromLane="0" toLane="0" via=":A6_5_0" tl="A6" linkIndex="5" dir="s" state="O"/>
    <connection from="A5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_9_0" tl="B5" linkIndex="9" dir="r" state="o"/>
    <connection from="A5B5" to="B5C5" fromLane="0" toLane="0" via=":B5_10_0" tl="B5" linkIndex="10" dir="s" state="o"/>
    <connection from="A5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_11_0" tl="B5" linkIndex="11" dir="l" state="o"/>
    <connection from="A6A5" to="A5A4" fromLane="0" toLane="0" via=":A5_0_0" tl="A5" linkIndex="0" dir="s" state="O"/>
    <connection from="A6A5" to="A5B5" fromLane="0" toLane="0" via=":A5_1_0" tl="A5" linkIndex="1" dir="l" state="o"/>
    <connection from="A6A7" to="A7B7" fromLane="0" toLane="0" via=":A7_4_0" tl="A7" linkIndex="4" dir="r" state="O"/>
    <connection from="A6A7" to="A7A8" fromLane="0" toLane="0" via=":A7_5_0" tl="A7" linkIndex="5" dir="s" state="O"/>
    <connection from="A6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_9_0" tl="B6" linkIndex="9" dir="r" state="o"/>
    <connection from="A6B6" to="B6C6" fromLane="0" toLane="0" via=":B6_10_0" tl="B6" linkIndex="10" dir="s" state="o"/>
    <connection from="A6B6" to="B6B7" fromLane="0" toLane="0" via=":B6_11_0" tl="B6" linkIndex="11" dir="l" state="o"/>
    <connection from="A7A6" to="A6A5" fromLane="0" toLane="0" via=":A6_0_0" tl="A6" linkIndex="0" dir="s" state="O"/>
    <connection from="A7A6" to="A6B6" fromLane="0" toLane="0" via=":A6_1_0" tl="A6" linkIndex="1" dir="l" state="o"/>
    <connection from="A7A8" to="A8B8" fromLane="0" toLane="0" via=":A8_4_0" tl="A8" linkIndex="4" dir="r" state="O"/>
    <connection from="A7A8" to="A8A9" fromLane="0" toLane="0" via=":A8_5_0" tl="A8" linkIndex="5" dir="s" state="O"/>
    <connection from="A7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_9_0" tl="B7" linkIndex="9" dir="r" state="o"/>
    <connection from="A7B7" to="B7C7" fromLane="0" toLane="0" via=":B7_10_0" tl="B7" linkIndex="10" dir="s" state="o"/>
    <connection from="A7B7" to="B7B8" fromLane="0" toLane="0" via=":B7_11_0" tl="B7" linkIndex="11" dir="l" state="o"/>
    <connection from="A8A7" to="A7A6" fromLane="0" toLane="0" via=":A7_0_0" tl="A7" linkIndex="0" dir="s" state="O"/>
    <connection from="A8A7" to="A7B7" fromLane="0" toLane="0" via=":A7_1_0" tl="A7" linkIndex="1" dir="l" state="o"/>
    <connection from="A8A9" to="A9B9" fromLane="0" toLane="0" via=":A9_1_0" tl="A9" linkIndex="1" dir="r" state="O"/>
    <connection from="A8B8" to="B8B7" fromLane="0" toLane="0" via=":B8_9_0" tl="B8" linkIndex="9" dir="r" state="o"/>
    <connection from="A8B8" to="B8C8" fromLane="0" toLane="0" via=":B8_10_0" tl="B8" linkIndex="10" dir="s" state="o"/>
    <connection from="A8B8" to="B8B9" fromLane="0" toLane="0" via=":B8_11_0" tl="B8" linkIndex="11" dir="l" state="o"/>
    <connection from="A9A8" to="A8A7" fromLane="0" toLane="0" via=":A8_0_0" tl="A8" linkIndex="0" dir="s" state="O"/>
    <connection from="A9A8" to="A8B8" fromLane="0" toLane="0" via=":A8_1_0" tl="A8" linkIndex="1" dir="l" state="o"/>
    <connection from="A9B9" to="B9B8" fromLane="0" toLane="0" via=":B9_4_0" tl="B9" linkIndex="4" dir="r" state="O"/>
    <connection from="A9B9" to="B9C9" fromLane="0" toLane="0" via=":B9_5_0" tl="B9" linkIndex="5" dir="s" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="r" state="O"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="O"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_2_0" tl="A2" linkIndex="2" dir="r" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_7_0" tl="B3" linkIndex="7" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_2_0" tl="A3" linkIndex="2" dir="r" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="r" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_7_0" tl="B4" linkIndex="7" dir="s" state="O"/>
    <connection from="B3B4" to="B4A4" fromLane="0" toLane="0" via=":B4_8_0" tl="B4" linkIndex="8" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="B4A4" to="A4A5" fromLane="0" toLane="0" via=":A4_2_0" tl="A4" linkIndex="2" dir="r" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_3_0" tl="A4" linkIndex="3" dir="l" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_6_0" tl="B5" linkIndex="6" dir="r" state="O"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_7_0" tl="B5" linkIndex="7" dir="s" state="O"/>
    <connection from="B4B5" to="B5A5" fromLane="0" toLane="0" via=":B5_8_0" tl="B5" linkIndex="8" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_9_0" tl="C4" linkIndex="9" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="s" state="o"/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="B5A5" to="A5A6" fromLane="0" toLane="0" via=":A5_2_0" tl="A5" linkIndex="2" dir="r" state="o"/>
    <connection from="B5A5" to="A5A4" fromLane="0" toLane="0" via=":A5_3_0" tl="A5" linkIndex="3" dir="l" state="o"/>
    <connection from="B5B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_2_0" tl="B4" linkIndex="2" dir="l" state="o"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_6_0" tl="B6" linkIndex="6" dir="r" state="O"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0" via=":B6_7_0" tl="B6" linkIndex="7" dir="s" state="O"/>
    <connection from="B5B6" to="B6A6" fromLane="0" toLane="0" via=":B6_8_0" tl="B6" linkIndex="8" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_9_0" tl="C5" linkIndex="9" dir="r" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_10_0" tl="C5" linkIndex="10" dir="s" state="o"/>
    <connection from="B5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_11_0" tl="C5" linkIndex="11" dir="l" state="o"/>
    <connection from="B6A6" to="A6A7" fromLane="0" toLane="0" via=":A6_2_0" tl="A6" linkIndex="2" dir="r" state="o"/>
    <connection from="B6A6" to="A6A5" fromLane="0" toLane="0" via=":A6_3_0" tl="A6" linkIndex="3" dir="l" state="o"/>
    <connection from="B6B5" to="B5A5" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="O"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" tl="B5" linkIndex="1" dir="s" state="O"/>
    <connection from="B6B5" to="B5C5" fromLane="0" toLane="0" via=":B5_2_0" tl="B5" linkIndex="2" dir="l" state="o"/>
    <connection from="B6B7" to="B7C7" fromLane="0" toLane="0" via=":B7_6_0" tl="B7" linkIndex="6" dir="r" state="O"/>
    <connection from="B6B7" to="B7B8" fromLane="0" toLane="0" via=":B7_7_0" tl="B7" linkIndex="7" dir="s" state="O"/>
    <connection from="B6B7" to="B7A7" fromLane="0" toLane="0" via=":B7_8_0" tl="B7" linkIndex="8" dir="l" state="o"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_9_0" tl="C6" linkIndex="9" dir="r" state="o"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_10_0" tl="C6" linkIndex="10" dir="s" state="o"/>
    <connection from="B6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_11_0" tl="C6" linkIndex="11" dir="l" state="o"/>
    <connection from="B7A7" to="A7A8" fromLane="0" toLane="0" via=":A7_2_0" tl="A7" linkIndex="2" dir="r" state="o"/>
    <connection from="B7A7" to="A7A6" fromLane="0" toLane="0" via=":A7_3_0" tl="A7" linkIndex="3" dir="l" state="o"/>
    <connection from="B7B6" to="B6A6" fromLane="0" toLane="0" via=":B6_0_0" tl="B6" linkIndex="0" dir="r" state="O"/>
    <connection from="B7B6" to="B6B5" fromLane="0" toLane="0" via=":B6_1_0" tl="B6" linkIndex="1" dir="s" state="O"/>
    <connection from="B7B6" to="B6C6" fromLane="0" toLane="0" via=":B6_2_0" tl="B6" linkIndex="2" dir="l" state="o"/>
    <connection from="B7B8" to="B8C8" fromLane="0" toLane="0" via=":B8_6_0" tl="B8" linkIndex="6" dir="r" state="O"/>
    <connection from="B7B8" to="B8B9" fromLane="0" toLane="0" via=":B8_7_0" tl="B8" linkIndex="7" dir="s" state="O"/>
    <connection from="B7B8" to="B8A8" fromLane="0" toLane="0" via=":B8_8_0" tl="B8" linkIndex="8" dir="l" state="o"/>
    <connection from="B7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_9_0" tl="C7" linkIndex="9" dir="r" state="o"/>
    <connection from="B7C7" to="C7D7" fromLane="0" toLane="0" via=":C7_10_0" tl="C7" linkIndex="10" dir="s" state="o"/>
    <connection from="B7C7" to="C7C8" fromLane="0" toLane="0" via=":C7_11_0" tl="C7" linkIndex="11" dir="l" state="o"/>
    <connection from="B8A8" to="A8A9" fromLane="0" toLane="0" via=":A8_2_0" tl="A8" linkIndex="2" dir="r" state="o"/>
    <connection from="B8A8" to="A8A7" fromLane="0" toLane="0" via=":A8_3_0" tl="A8" linkIndex="3" dir="l" state="o"/>
    <connection from="B8B7" to="B7A7" fromLane="0" toLane="0" via=":B7_0_0" tl="B7" linkIndex="0" dir="r" state="O"/>
    <connection from="B8B7" to="B7B6" fromLane="0" toLane="0" via=":B7_1_0" tl="B7" linkIndex="1" dir="s" state="O"/>
    <connection from="B8B7" to="B7C7" fromLane="0" toLane="0" via=":B7_2_0" tl="B7" linkIndex="2" dir="l" state="o"/>
    <connection from="B8B9" to="B9C9" fromLane="0" toLane="0" via=":B9_2_0" tl="B9" linkIndex="2" dir="r" state="o"/>
    <connection from="B8B9" to="B9A9" fromLane="0" toLane="0" via=":B9_3_0" tl="B9" linkIndex="3" dir="l" state="o"/>
    <connection from="B8C8" to="C8C7" fromLane="0" toLane="0" via=":C8_9_0" tl="C8" linkIndex="9" dir="r" state="o"/>
    <connection from="B8C8" to="C8D8" fromLane="0" toLane="0" via=":C8_10_0" tl="C8" linkIndex="10" dir="s" state="o"/>
    <connection from="B8C8" to="C8C9" fromLane="0" toLane="0" via=":C8_11_0" tl="C8" linkIndex="11" dir="l" state="o"/>
    <connection from="B9A9" to="A9A8" fromLane="0" toLane="0" via=":A9_0_0" tl="A9" linkIndex="0" dir="l" state="O"/>
    <connection from="B9B8" to="B8A8" fromLane="0" toLane="0" via=":B8_0_0" tl="B8" linkIndex="0" dir="r" state="O"/>
    <connection from="B9B8" to="B8B7" fromLane="0" toLane="0" via=":B8_1_0" tl="B8" linkIndex="1" dir="s" state="O"/>
    <connection from="B9B8" to="B8C8" fromLane="0" toLane="0" via=":B8_2_0" tl="B8" linkIndex="2" dir="l" state="o"/>
    <connection from="B9C9" to="C9C8" fromLane="0" toLane="0" via=":C9_4_0" tl="C9" linkIndex="4" dir="r" state="O"/>
    <connection from="B9C9" to="C9D9" fromLane="0" toLane="0" via=":C9_5_0" tl="C9" linkIndex="5" dir="s" state="O"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" tl="B0" linkIndex="2" dir="r" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="s" state="O"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="O"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_10_0" tl="D1" linkIndex="10" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_6_0" tl="C3" linkIndex="6" dir="r" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_7_0" tl="C3" linkIndex="7" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" tl="D2" linkIndex="10" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_6_0" tl="C4" linkIndex="6" dir="r" state="O"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_7_0" tl="C4" linkIndex="7" dir="s" state="O"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_10_0" tl="D3" linkIndex="10" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="r" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3" to="C3D3" fromLane="0" toLane="0" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_6_0" tl="C5" linkIndex="6" dir="r" state="O"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_7_0" tl="C5" linkIndex="7" dir="s" state="O"/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_8_0" tl="C5" linkIndex="8" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_9_0" tl="D4" linkIndex="9" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_10_0" tl="D4" linkIndex="10" dir="s" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_11_0" tl="D4" linkIndex="11" dir="l" state="o"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_3_0" tl="B5" linkIndex="3" dir="r" state="o"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0" via=":B5_4_0" tl="B5" linkIndex="4" dir="s" state="o"/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_5_0" tl="B5" linkIndex="5" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="O"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="C5C4" to="C4D4" fromLane="0" toLane="0" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_6_0" tl="C6" linkIndex="6" dir="r" state="O"/>
    <connection from="C5C6" to="C6C7" fromLane="0" toLane="0" via=":C6_7_0" tl="C6" linkIndex="7" dir="s" state="O"/>
    <connection from="C5C6" to="C6B6" fromLane="0" toLane="0" via=":C6_8_0" tl="C6" linkIndex="8" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_9_0" tl="D5" linkIndex="9" dir="r" state="o"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_10_0" tl="D5" linkIndex="10" dir="s" state="o"/>
    <connection from="C5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_11_0" tl="D5" linkIndex="11" dir="l" state="o"/>
    <connection from="C6B6" to="B6B7" fromLane="0" toLane="0" via=":B6_3_0" tl="B6" linkIndex="3" dir="r" state="o"/>
    <connection from="C6B6" to="B6A6" fromLane="0" toLane="0" via=":B6_4_0" tl="B6" linkIndex="4" dir="s" state="o"/>
    <connection from="C6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_5_0" tl="B6" linkIndex="5" dir="l" state="o"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="O"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_1_0" tl="C5" linkIndex="1" dir="s" state="O"/>
    <connection from="C6C5" to="C5D5" fromLane="0" toLane="0" via=":C5_2_0" tl="C5" linkIndex="2" dir="l" state="o"/>
    <connection from="C6C7" to="C7D7" fromLane="0" toLane="0" via=":C7_6_0" tl="C7" linkIndex="6" dir="r" state="O"/>
    <connection from="C6C7" to="C7C8" fromLane="0" toLane="0" via=":C7_7_0" tl="C7" linkIndex="7" dir="s" state="O"/>
    <connection from="C6C7" to="C7B7" fromLane="0" toLane="0" via=":C7_8_0" tl="C7" linkIndex="8" dir="l" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_9_0" tl="D6" linkIndex="9" dir="r" state="o"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_10_0" tl="D6" linkIndex="10" dir="s" state="o"/>
    <connection from="C6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_11_0" tl="D6" linkIndex="11" dir="l" state="o"/>
    <connection from="C7B7" to="B7B8" fromLane="0" toLane="0" via=":B7_3_0" tl="B7" linkIndex="3" dir="r" state="o"/>
    <connection from="C7B7" to="B7A7" fromLane="0" toLane="0" via=":B7_4_0" tl="B7" linkIndex="4" dir="s" state="o"/>
    <connection from="C7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_5_0" tl="B7" linkIndex="5" dir="l" state="o"/>
    <connection from="C7C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" tl="C6" linkIndex="0" dir="r" state="O"/>
    <connection from="C7C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" tl="C6" linkIndex="1" dir="s" state="O"/>
    <connection from="C7C6" to="C6D6" fromLane="0" toLane="0" via=":C6_2_0" tl="C6" linkIndex="2" dir="l" state="o"/>
    <connection from="C7C8" to="C8D8" fromLane="0" toLane="0" via=":C8_6_0" tl="C8" linkIndex="6" dir="r" state="O"/>
    <connection from="C7C8" to="C8C9" fromLane="0" toLane="0" via=":C8_7_0" tl="C8" linkIndex="7" dir="s" state="O"/>
    <connection from="C7C8" to="C8B8" fromLane="0" toLane="0" via=":C8_8_0" tl="C8" linkIndex="8" dir="l" state="o"/>
    <connection from="C7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_9_0" tl="D7" linkIndex="9" dir="r" state="o"/>
    <connection from="C7D7" to="D7E7" fromLane="0" toLane="0" via=":D7_10_0" tl="D7" linkIndex="10" dir="s" state="o"/>
    <connection from="C7D7" to="D7D8" fromLane="0" toLane="0" via=":D7_11_0" tl="D7" linkIndex="11" dir="l" state="o"/>
    <connection from="C8B8" to="B8B9" fromLane="0" toLane="0" via=":B8_3_0" tl="B8" linkIndex="3" dir="r" state="o"/>
    <connection from="C8B8" to="B8A8" fromLane="0" toLane="0" via=":B8_4_0" tl="B8" linkIndex="4" dir="s" state="o"/>
    <connection from="C8B8" to="B8B7" fromLane="0" toLane="0" via=":B8_5_0" tl="B8" linkIndex="5" dir="l" state="o"/>
    <connection from="C8C7" to="C7B7" fromLane="0" toLane="0" via=":C7_0_0" tl="C7" linkIndex="0" dir="r" state="O"/>
    <connection from="C8C7" to="C7C6" fromLane="0" toLane="0" via=":C7_1_0" tl="C7" linkIndex="1" dir="s" state="O"/>
    <connection from="C8C7" to="C7D7" fromLane="0" toLane="0" via=":C7_2_0" tl="C7" linkIndex="2" dir="l" state="o"/>
    <connection from="C8C9" to="C9D9" fromLane="0" toLane="0" via=":C9_2_0" tl="C9" linkIndex="2" dir="r" state="o"/>
    <connection from="C8C9" to="C9B9" fromLane="0" toLane="0" via=":C9_3_0" tl="C9" linkIndex="3" dir="l" state="o"/>
    <connection from="C8D8" to="D8D7" fromLane="0" toLane="0" via=":D8_9_0" tl="D8" linkIndex="9" dir="r" state="o"/>
    <connection from="C8D8" to="D8E8" fromLane="0" toLane="0" via=":D8_10_0" tl="D8" linkIndex="10" dir="s" state="o"/>
    <connection from="C8D8" to="D8D9" fromLane="0" toLane="0" via=":D8_11_0" tl="D8" linkIndex="11" dir="l" state="o"/>
    <connection from="C9B9" to="B9A9" fromLane="0" toLane="0" via=":B9_0_0" tl="B9" linkIndex="0" dir="s" state="O"/>
    <connection from="C9B9" to="B9B8" fromLane="0" toLane="0" via=":B9_1_0" tl="B9" linkIndex="1" dir="l" state="o"/>
    <connection from="C9C8" to="C8B8" fromLane="0" toLane="0" via=":C8_0_0" tl="C8" linkIndex="0" dir="r" state="O"/>
    <connection from="C9C8" to="C8C7" fromLane="0" toLane="0" via=":C8_1_0" tl="C8" linkIndex="1" dir="s" state="O"/>
    <connection from="C9C8" to="C8D8" fromLane="0" toLane="0" via=":C8_2_0" tl="C8" linkIndex="2" dir="l" state="o"/>
    <connection from="C9D9" to="D9D8" fromLane="0" toLane="0" via=":D9_4_0" tl="D9" linkIndex="4" dir="r" state="O"/>
    <connection from="C9D9" to="D9E9" fromLane="0" toLane="0" via=":D9_5_0" tl="D9" linkIndex="5" dir="s" state="O"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" tl="C0" linkIndex="2" dir="r" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="s" state="O"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="D0E0" to="E0F0" fromLane="0" toLane="0" via=":E0_4_0" tl="E0" linkIndex="4" dir="s" state="O"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_5_0" tl="E0" linkIndex="5" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_7_0" tl="D2" linkIndex="7" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_9_0" tl="E1" linkIndex="9" dir="r" state="o"/>
    <connection from="D1E1" to="E1F1" fromLane="0" toLane="0" via=":E1_10_0" tl="E1" linkIndex="10" dir="s" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_11_0" tl="E1" linkIndex="11" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1E1" fromLane="0" toLane="0" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="r" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_7_0" tl="D3" linkIndex="7" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_9_0" tl="E2" linkIndex="9" dir="r" state="o"/>
    <connection from="D2E2" to="E2F2" fromLane="0" toLane="0" via=":E2_10_0" tl="E2" linkIndex="10" dir="s" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_11_0" tl="E2" linkIndex="11" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2" to="D2E2" fromLane="0" toLane="0" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="r" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_7_0" tl="D4" linkIndex="7" dir="s" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_8_0" tl="D4" linkIndex="8" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_9_0" tl="E3" linkIndex="9" dir="r" state="o"/>
    <connection from="D3E3" to="E3F3" fromLane="0" toLane="0" via=":E3_10_0" tl="E3" linkIndex="10" dir="s" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_11_0" tl="E3" linkIndex="11" dir="l" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="D4D3" to="D3E3" fromLane="0" toLane="0" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_6_0" tl="D5" linkIndex="6" dir="r" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_7_0" tl="D5" linkIndex="7" dir="s" state="O"/>
    <connection from="D4D5" to="D5C5" fromLane="0" toLane="0" via=":D5_8_0" tl="D5" linkIndex="8" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_9_0" tl="E4" linkIndex="9" dir="r" state="o"/>
    <connection from="D4E4" to="E4F4" fromLane="0" toLane="0" via=":E4_10_0" tl="E4" linkIndex="10" dir="s" state="o"/>
    <connection from="D4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_11_0" tl="E4" linkIndex="11" dir="l" state="o"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_3_0" tl="C5" linkIndex="3" dir="r" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_4_0" tl="C5" linkIndex="4" dir="s" state="o"/>
    <connection from="D5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_5_0" tl="C5" linkIndex="5" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="D5D4" to="D4E4" fromLane="0" toLane="0" via=":D4_2_0" tl="D4" linkIndex="2" dir="l" state="o"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_6_0" tl="D6" linkIndex="6" dir="r" state="O"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="0" via=":D6_7_0" tl="D6" linkIndex="7" dir="s" state="O"/>
    <connection from="D5D6" to="D6C6" fromLane="0" toLane="0" via=":D6_8_0" tl="D6" linkIndex="8" dir="l" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_9_0" tl="E5" linkIndex="9" dir="r" state="o"/>
    <connection from="D5E5" to="E5F5" fromLane="0" toLane="0" via=":E5_10_0" tl="E5" linkIndex="10" dir="s" state="o"/>
    <connection from="D5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_11_0" tl="E5" linkIndex="11" dir="l" state="o"/>
    <connection from="D6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_3_0" tl="C6" linkIndex="3" dir="r" state="o"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_4_0" tl="C6" linkIndex="4" dir="s" state="o"/>
    <connection from="D6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_5_0" tl="C6" linkIndex="5" dir="l" state="o"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="O"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_1_0" tl="D5" linkIndex="1" dir="s" state="O"/>
    <connection from="D6D5" to="D5E5" fromLane="0" toLane="0" via=":D5_2_0" tl="D5" linkIndex="2" dir="l" state="o"/>
    <connection from="D6D7" to="D7E7" fromLane="0" toLane="0" via=":D7_6_0" tl="D7" linkIndex="6" dir="r" state="O"/>
    <connection from="D6D7" to="D7D8" fromLane="0" toLane="0" via=":D7_7_0" tl="D7" linkIndex="7" dir="s" state="O"/>
    <connection from="D6D7" to="D7C7" fromLane="0" toLane="0" via=":D7_8_0" tl="D7" linkIndex="8" dir="l" state="o"/>
    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_9_0" tl="E6" linkIndex="9" dir="r" state="o"/>
    <connection from="D6E6" to="E6F6" fromLane="0" toLane="0" via=":E6_10_0" tl="E6" linkIndex="10" dir="s" state="o"/>
    <connection from="D6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_11_0" tl="E6" linkIndex="11" dir="l" state="o"/>
    <connection from="D7C7" to="C7C8" fromLane="0" toLane="0" via=":C7_3_0" tl="C7" linkIndex="3" dir="r" state="o"/>
    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0" via=":C7_4_0" tl="C7" linkIndex="4" dir="s" state="o"/>
    <connection from="D7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_5_0" tl="C7" linkIndex="5" dir="l" state="o"/>
    <connection from="D7D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" tl="D6" linkIndex="0" dir="r" state="O"/>
    <connection from="D7D6" to="D6D5" fromLane="0" toLane="0" via=":D6_1_0" tl="D6" linkIndex="1" dir="s" state="O"/>
    <connection from="D7D6" to="D6E6" fromLane="0" toLane="0" via=":D6_2_0" tl="D6" linkIndex="2" dir="l" state="o"/>
    <connection from="D7D8" to="D8E8" fromLane="0" toLane="0" via=":D8_6_0" tl="D8" linkIndex="6" dir="r" state="O"/>
    <connection from="D7D8" to="D8D9" fromLane="0" toLane="0" via=":D8_7_0" tl="D8" linkIndex="7" dir="s" state="O"/>
    <connection from="D7D8" to="D8C8" fromLane="0" toLane="0" via=":D8_8_0" tl="D8" linkIndex="8" dir="l" state="o"/>
    <connection from="D7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_9_0" tl="E7" linkIndex="9" dir="r" state="o"/>
    <connection from="D7E7" to="E7F7" fromLane="0" toLane="0" via=":E7_10_0" tl="E7" linkIndex="10" dir="s" state="o"/>
    <connection from="D7E7" to="E7E8" fromLane="0" toLane="0" via=":E7_11_0" tl="E7" linkIndex="11" dir="l" state="o"/>
    <connection from="D8C8" to="C8C9" fromLane="0" toLane="0" via=":C8_3_0" tl="C8" linkIndex="3" dir="r" state="o"/>
    <connection from="D8C8" to="C8B8" fromLane="0" toLane="0" via=":C8_4_0" tl="C8" linkIndex="4" dir="s" state="o"/>
    <connection from="D8C8" to="C8C7" fromLane="0" toLane="0" via=":C8_5_0" tl="C8" linkIndex="5" dir="l" state="o"/>
    <connection from="D8D7" to="D7C7" fromLane="0" toLane="0" via=":D7_0_0" tl="D7" linkIndex="0" dir="r" state="O"/>
    <connection from="D8D7" to="D7D6" fromLane="0" toLane="0" via=":D7_1_0" tl="D7" linkIndex="1" dir="s" state="O"/>
    <connection from="D8D7" to="D7E7" fromLane="0" toLane="0" via=":D7_2_0" tl="D7" linkIndex="2" dir="l" state="o"/>
    <connection from="D8D9" to="D9E9" fromLane="0" toLane="0" via=":D9_2_0" tl="D9" linkIndex="2" dir="r" state="o"/>
    <connection from="D8D9" to="D9C9" fromLane="0" toLane="0" via=":D9_3_0" tl="D9" linkIndex="3" dir="l" state="o"/>
    <connection from="D8E8" to="E8E7" fromLane="0" toLane="0" via=":E8_9_0" tl="E8" linkIndex="9" dir="r" state="o"/>
    <connection from="D8E8" to="E8F8" fromLane="0" toLane="0" via=":E8_10_0" tl="E8" linkIndex="10" dir="s" state="o"/>
    <connection from="D8E8" to="E8E9" fromLane="0" toLane="0" via=":E8_11_0" tl="E8" linkIndex="11" dir="l" state="o"/>
    <connection from="D9C9" to="C9B9" fromLane="0" toLane="0" via=":C9_0_0" tl="C9" linkIndex="0" dir="s" state="O"/>
    <connection from="D9C9" to="C9C8" fromLane="0" toLane="0" via=":C9_1_0" tl="C9" linkIndex="1" dir="l" state="o"/>
    <connection from="D9D8" to="D8C8" fromLane="0" toLane="0" via=":D8_0_0" tl="D8" linkIndex="0" dir="r" state="O"/>
    <connection from="D9D8" to="D8D7" fromLane="0" toLane="0" via=":D8_1_0" tl="D8" linkIndex="1" dir="s" state="O"/>
    <connection from="D9D8" to="D8E8" fromLane="0" toLane="0" via=":D8_2_0" tl="D8" linkIndex="2" dir="l" state="o"/>
    <connection from="D9E9" to="E9E8" fromLane="0" toLane="0" via=":E9_4_0" tl="E9" linkIndex="4" dir="r" state="O"/>
    <connection from="D9E9" to="E9F9" fromLane="0" toLane="0" via=":E9_5_0" tl="E9" linkIndex="5" dir="s" state="O"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_2_0" tl="D0" linkIndex="2" dir="r" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_3_0" tl="D0" linkIndex="3" dir="s" state="O"/>
    <connection from="E0E1" to="E1F1" fromLane="0" toLane="0" via=":E1_6_0" tl="E1" linkIndex="6" dir="r" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_7_0" tl="E1" linkIndex="7" dir="s" state="O"/>
    <connection from="E0E1" to="E1D1" fromLane="0" toLane="0" via=":E1_8_0" tl="E1" linkIndex="8" dir="l" state="o"/>
    <connection from="E0F0" to="F0G0" fromLane="0" toLane="0" via=":F0_4_0" tl="F0" linkIndex="4" dir="s" state="O"/>
    <connection from="E0F0" to="F0F1" fromLane="0" toLane="0" via=":F0_5_0" tl="F0" linkIndex="5" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="o"/>
    <connection from="E1E0" to="E0F0" fromLane="0" toLane="0" via=":E0_1_0" tl="E0" linkIndex="1" dir="l" state="o"/>
    <connection from="E1E2" to="E2F2" fromLane="0" toLane="0" via=":E2_6_0" tl="E2" linkIndex="6" dir="r" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_7_0" tl="E2" linkIndex="7" dir="s" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="0" toLane="0" via=":E2_8_0" tl="E2" linkIndex="8" dir="l" state="o"/>
    <connection from="E1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_9_0" tl="F1" linkIndex="9" dir="r" state="o"/>
    <connection from="E1F1" to="F1G1" fromLane="0" toLane="0" via=":F1_10_0" tl="F1" linkIndex="10" dir="s" state="o"/>
    <connection from="E1F1" to="F1F2" fromLane="0" toLane="0" via=":F1_11_0" tl="F1" linkIndex="11" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1" to="E1F1" fromLane="0" toLane="0" via=":E1_2_0" tl="E1" linkIndex="2" dir="l" state="o"/>
    <connection from="E2E3" to="E3F3" fromLane="0" toLane="0" via=":E3_6_0" tl="E3" linkIndex="6" dir="r" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_7_0" tl="E3" linkIndex="7" dir="s" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="0" toLane="0" via=":E3_8_0" tl="E3" linkIndex="8" dir="l" state="o"/>
    <connection from="E2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_9_0" tl="F2" linkIndex="9" dir="r" state="o"/>
    <connection from="E2F2" to="F2G2" fromLane="0" toLane="0" via=":F2_10_0" tl="F2" linkIndex="10" dir="s" state="o"/>
    <connection from="E2F2" to="F2F3" fromLane="0" toLane="0" via=":F2_11_0" tl="F2" linkIndex="11" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E2" to="E2F2" fromLane="0" toLane="0" via=":E2_2_0" tl="E2" linkIndex="2" dir="l" state="o"/>
    <connection from="E3E4" to="E4F4" fromLane="0" toLane="0" via=":E4_6_0" tl="E4" linkIndex="6" dir="r" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_7_0" tl="E4" linkIndex="7" dir="s" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="0" toLane="0" via=":E4_8_0" tl="E4" linkIndex="8" dir="l" state="o"/>
    <connection from="E3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_9_0" tl="F3" linkIndex="9" dir="r" state="o"/>
    <connection from="E3F3" to="F3G3" fromLane="0" toLane="0" via=":F3_10_0" tl="F3" linkIndex="10" dir="s" state="o"/>
    <connection from="E3F3" to="F3F4" fromLane="0" toLane="0" via=":F3_11_0" tl="F3" linkIndex="11" dir="l" state="o"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_3_0" tl="D4" linkIndex="3" dir="r" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_4_0" tl="D4" linkIndex="4" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3" to="E3F3" fromLane="0" toLane="0" via=":E3_2_0" tl="E3" linkIndex="2" dir="l" state="o"/>
    <connection from="E4E5" to="E5F5" fromLane="0" toLane="0" via=":E5_6_0" tl="E5" linkIndex="6" dir="r" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_7_0" tl="E5" linkIndex="7" dir="s" state="O"/>
    <connection from="E4E5" to="E5D5" fromLane="0" toLane="0" via=":E5_8_0" tl="E5" linkIndex="8" dir="l" state="o"/>
    <connection from="E4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_9_0" tl="F4" linkIndex="9" dir="r" state="o"/>
    <connection from="E4F4" to="F4G4" fromLane="0" toLane="0" via=":F4_10_0" tl="F4" linkIndex="10" dir="s" state="o"/>
    <connection from="E4F4" to="F4F5" fromLane="0" toLane="0" via=":F4_11_0" tl="F4" linkIndex="11" dir="l" state="o"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_3_0" tl="D5" linkIndex="3" dir="r" state="o"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_4_0" tl="D5" linkIndex="4" dir="s" state="o"/>
    <connection from="E5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_5_0" tl="D5" linkIndex="5" dir="l" state="o"/>
    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="O"/>
    <connection from="E5E4" to="E4F4" fromLane="0" toLane="0" via=":E4_2_0" tl="E4" linkIndex="2" dir="l" state="o"/>
    <connection from="E5E6" to="E6F6" fromLane="0" toLane="0" via=":E6_6_0" tl="E6" linkIndex="6" dir="r" state="O"/>
    <connection from="E5E6" to="E6E7" fromLane="0" toLane="0" via=":E6_7_0" tl="E6" linkIndex="7" dir="s" state="O"/>
    <connection from="E5E6" to="E6D6" fromLane="0" toLane="0" via=":E6_8_0" tl="E6" linkIndex="8" dir="l" state="o"/>
    <connection from="E5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_9_0" tl="F5" linkIndex="9" dir="r" state="o"/>
    <connection from="E5F5" to="F5G5" fromLane="0" toLane="0" via=":F5_10_0" tl="F5" linkIndex="10" dir="s" state="o"/>
    <connection from="E5F5" to="F5F6" fromLane="0" toLane="0" via=":F5_11_0" tl="F5" linkIndex="11" dir="l" state="o"/>
    <connection from="E6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_3_0" tl="D6" linkIndex="3" dir="r" state="o"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_4_0" tl="D6" linkIndex="4" dir="s" state="o"/>
    <connection from="E6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_5_0" tl="D6" linkIndex="5" dir="l" state="o"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0" via=":E5_0_0" tl="E5" linkIndex="0" dir="r" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_1_0" tl="E5" linkIndex="1" dir="s" state="O"/>
    <connection from="E6E5" to="E5F5" fromLane="0" toLane="0" via=":E5_2_0" tl="E5" linkIndex="2" dir="l" state="o"/>
    <connection from="E6E7" to="E7F7" fromLane="0" toLane="0" via=":E7_6_0" tl="E7" linkIndex="6" dir="r" state="O"/>
    <connection from="E6E7" to="E7E8" fromLane="0" toLane="0" via=":E7_7_0" tl="E7" linkIndex="7" dir="s" state="O"/>
    <connection from="E6E7" to="E7D7" fromLane="0" toLane="0" via=":E7_8_0" tl="E7" linkIndex="8" dir="l" state="o"/>
    <connection from="E6F6" to="F6F5" fromLane="0" toLane="0" via=":F6_9_0" tl="F6" linkIndex="9" dir="r" state="o"/>
    <connection from="E6F6" to="F6G6" fromLane="0" toLane="0" via=":F6_10_0" tl="F6" linkIndex="10" dir="s" state="o"/>
    <connection from="E6F6" to="F6F7" fromLane="0" toLane="0" via=":F6_11_0" tl="F6" linkIndex="11" dir="l" state="o"/>
    <connection from="E7D7" to="D7D8" fromLane="0" toLane="0" via=":D7_3_0" tl="D7" linkIndex="3" dir="r" state="o"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0" via=":D7_4_0" tl="D7" linkIndex="4" dir="s" state="o"/>
    <connection from="E7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_5_0" tl="D7" linkIndex="5" dir="l" state="o"/>
    <connection from="E7E6" to="E6D6" fromLane="0" toLane="0" via=":E6_0_0" tl="E6" linkIndex="0" dir="r" state="O"/>
    <connection from="E7E6" to="E6E5" fromLane="0" toLane="0" via=":E6_1_0" tl="E6" linkIndex="1" dir="s" state="O"/>
    <connection from="E7E6" to="E6F6" fromLane="0" toLane="0" via=":E6_2_0" tl="E6" linkIndex="2" dir="l" state="o"/>
    <connection from="E7E8" to="E8F8" fromLane="0" toLane="0" via=":E8_6_0" tl="E8" linkIndex="6" dir="r" state="O"/>
    <connection from="E7E8" to="E8E9" fromLane="0" toLane="0" via=":E8_7_0" tl="E8" linkIndex="7" dir="s" state="O"/>
    <connection from="E7E8" to="E8D8" fromLane="0" toLane="0" via=":E8_8_0" tl="E8" linkIndex="8" dir="l" state="o"/>
    <connection from="E7F7" to="F7F6" fromLane="0" toLane="0" via=":F7_9_0" tl="F7" linkIndex="9" dir="r" state="o"/>
    <connection from="E7F7" to="F7G7" fromLane="0" toLane="0" via=":F7_10_0" tl="F7" linkIndex="10" dir="s" state="o"/>
    <connection from="E7F7" to="F7F8" fromLane="0" toLane="0" via=":F7_11_0" tl="F7" linkIndex="11" dir="l" state="o"/>
    <connection from="E8D8" to="D8D9" fromLane="0" toLane="0" via=":D8_3_0" tl="D8" linkIndex="3" dir="r" state="o"/>
    <connection from="E8D8" to="D8C8" fromLane="0" toLane="0" via=":D8_4_0" tl="D8" linkIndex="4" dir="s" state="o"/>
    <connection from="E8D8" to="D8D7" fromLane="0" toLane="0" via=":D8_5_0" tl="D8" linkIndex="5" dir="l" state="o"/>
    <connection from="E8E7" to="E7D7" fromLane="0" toLane="0" via=":E7_0_0" tl="E7" linkIndex="0" dir="r" state="O"/>
    <connection from="E8E7" to="E7E6" fromLane="0" toLane="0" via=":E7_1_0" tl="E7" linkIndex="1" dir="s" state="O"/>
    <connection from="E8E7" to="E7F7" fromLane="0" toLane="0" via=":E7_2_0" tl="E7" linkIndex="2" dir="l" state="o"/>
    <connection from="E8E9" to="E9F9" fromLane="0" toLane="0" via=":E9_2_0" tl="E9" linkIndex="2" dir="r" state="o"/>
    <connection from="E8E9" to="E9D9" fromLane="0" toLane="0" via=":E9_3_0" tl="E9" linkIndex="3" dir="l" state="o"/>
    <connection from="E8F8" to="F8F7" fromLane="0" toLane="0" via=":F8_9_0" tl="F8" linkIndex="9" dir="r" state="o"/>
    <connection from="E8F8" to="F8G8" fromLane="0" toLane="0" via=":F8_10_0" tl="F8" linkIndex="10" dir="s" state="o"/>
    <connection from="E8F8" to="F8F9" fromLane="0" toLane="0" via=":F8_11_0" tl="F8" linkIndex="11" dir="l" state="o"/>
    <connection from="E9D9" to="D9C9" fromLane="0" toLane="0" via=":D9_0_0" tl="D9" linkIndex="0" dir="s" state="O"/>
    <connection from="E9D9" to="D9D8" fromLane="0" toLane="0" via=":D9_1_0" tl="D9" linkIndex="1" dir="l" state="o"/>
    <connection from="E9E8" to="E8D8" fromLane="0" toLane="0" via=":E8_0_0" tl="E8" linkIndex="0" dir="r" state="O"/>
    <connection from="E9E8" to="E8E7" fromLane="0" toLane="0" via=":E8_1_0" tl="E8" linkIndex="1" dir="s" state="O"/>
    <connection from="E9E8" to="E8F8" fromLane="0" toLane="0" via=":E8_2_0" tl="E8" linkIndex="2" dir="l" state="o"/>
    <connection from="E9F9" to="F9F8" fromLane="0" toLane="0" via=":F9_4_0" tl="F9" linkIndex="4" dir="r" state="O"/>
    <connection from="E9F9" to="F9G9" fromLane="0" toLane="0" via=":F9_5_0" tl="F9" linkIndex="5" dir="s" state="O"/>
    <connection from="F0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_2_0" tl="E0" linkIndex="2" dir="r" state="O"/>
    <connection from="F0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_3_0" tl="E0" linkIndex="3" dir="s" state="O"/>
    <connection from="F0F1" to="F1G1" fromLane="0" toLane="0" via=":F1_6_0" tl="F1" linkIndex="6" dir="r" state="O"/>
    <connection from="F0F1" to="F1F2" fromLane="0" toLane="0" via=":F1_7_0" tl="F1" linkIndex="7" dir="s" state="O"/>
    <connection from="F0F1" to="F1E1" fromLane="0" toLane="0" via=":F1_8_0" tl="F1" linkIndex="8" dir="l" state="o"/>
    <connection from="F0G0" to="G0H0" fromLane="0" toLane="0" via=":G0_4_0" tl="G0" linkIndex="4" dir="s" state="O"/>
    <connection from="F0G0" to="G0G1" fromLane="0" toLane="0" via=":G0_5_0" tl="G0" linkIndex="5" dir="l" state="o"/>
    <connection from="F1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_3_0" tl="E1" linkIndex="3" dir="r" state="o"/>
    <connection from="F1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_4_0" tl="E1" linkIndex="4" dir="s" state="o"/>
    <connection from="F1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_5_0" tl="E1" linkIndex="5" dir="l" state="o"/>
    <connection from="F1F0" to="F0E0" fromLane="0" toLane="0" via=":F0_0_0" tl="F0" linkIndex="0" dir="r" state="o"/>
    <connection from="F1F0" to="F0G0" fromLane="0" toLane="0" via=":F0_1_0" tl="F0" linkIndex="1" dir="l" state="o"/>
    <connection from="F1F2" to="F2G2" fromLane="0" toLane="0" via=":F2_6_0" tl="F2" linkIndex="6" dir="r" state="O"/>
    <connection from="F1F2" to="F2F3" fromLane="0" toLane="0" via=":F2_7_0" tl="F2" linkIndex="7" dir="s" state="O"/>
    <connection from="F1F2" to="F2E2" fromLane="0" toLane="0" via=":F2_8_0" tl="F2" linkIndex="8" dir="l" state="o"/>
    <connection from="F1G1" to="G1G0" fromLane="0" toLane="0" via=":G1_9_0" tl="G1" linkIndex="9" dir="r" state="o"/>
    <connection from="F1G1" to="G1H1" fromLane="0" toLane="0" via=":G1_10_0" tl="G1" linkIndex="10" dir="s" state="o"/>
    <connection from="F1G1" to="G1G2" fromLane="0" toLane="0" via=":G1_11_0" tl="G1" linkIndex="11" dir="l" state="o"/>
    <connection from="F2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_3_0" tl="E2" linkIndex="3" dir="r" state="o"/>
    <connection from="F2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_4_0" tl="E2" linkIndex="4" dir="s" state="o"/>
    <connection from="F2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_5_0" tl="E2" linkIndex="5" dir="l" state="o"/>
    <connection from="F2F1" to="F1E1" fromLane="0" toLane="0" via=":F1_0_0" tl="F1" linkIndex="0" dir="r" state="O"/>
    <connection from="F2F1" to="F1F0" fromLane="0" toLane="0" via=":F1_1_0" tl="F1" linkIndex="1" dir="s" state="O"/>
    <connection from="F2F1" to="F1G1" fromLane="0" toLane="0" via=":F1_2_0" tl="F1" linkIndex="2" dir="l" state="o"/>
    <connection from="F2F3" to="F3G3" fromLane="0" toLane="0" via=":F3_6_0" tl="F3" linkIndex="6" dir="r" state="O"/>
    <connection from="F2F3" to="F3F4" fromLane="0" toLane="0" via=":F3_7_0" tl="F3" linkIndex="7" dir="s" state="O"/>
    <connection from="F2F3" to="F3E3" fromLane="0" toLane="0" via=":F3_8_0" tl="F3" linkIndex="8" dir="l" state="o"/>
    <connection from="F2G2" to="G2G1" fromLane="0" toLane="0" via=":G2_9_0" tl="G2" linkIndex="9" dir="r" state="o"/>
    <connection from="F2G2" to="G2H2" fromLane="0" toLane="0" via=":G2_10_0" tl="G2" linkIndex="10" dir="s" state="o"/>
    <connection from="F2G2" to="G2G3" fromLane="0" toLane="0" via=":G2_11_0" tl="G2" linkIndex="11" dir="l" state="o"/>
    <connection from="F3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_3_0" tl="E3" linkIndex="3" dir="r" state="o"/>
    <connection from="F3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_4_0" tl="E3" linkIndex="4" dir="s" state="o"/>
    <connection from="F3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_5_0" tl="E3" linkIndex="5" dir="l" state="o"/>
    <connection from="F3F2" to="F2E2" fromLane="0" toLane="0" via=":F2_0_0" tl="F2" linkIndex="0" dir="r" state="O"/>
    <connection from="F3F2" to="F2F1" fromLane="0" toLane="0" via=":F2_1_0" tl="F2" linkIndex="1" dir="s" state="O"/>
    <connection from="F3F2" to="F2G2" fromLane="0" toLane="0" via=":F2_2_0" tl="F2" linkIndex="2" dir="l" state="o"/>
    <connection from="F3F4" to="F4G4" fromLane="0" toLane="0" via=":F4_6_0" tl="F4" linkIndex="6" dir="r" state="O"/>
    <connection from="F3F4" to="F4F5" fromLane="0" toLane="0" via=":F4_7_0" tl="F4" linkIndex="7" dir="s" state="O"/>
    <connection from="F3F4" to="F4E4" fromLane="0" toLane="0" via=":F4_8_0" tl="F4" linkIndex="8" dir="l" state="o"/>
    <connection from="F3G3" to="G3G2" fromLane="0" toLane="0" via=":G3_9_0" tl="G3" linkIndex="9" dir="r" state="o"/>
    <connection from="F3G3" to="G3H3" fromLane="0" toLane="0" via=":G3_10_0" tl="G3" linkIndex="10" dir="s" state="o"/>
    <connection from="F3G3" to="G3G4" fromLane="0" toLane="0" via=":G3_11_0" tl="G3" linkIndex="11" dir="l" state="o"/>
    <connection from="F4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_3_0" tl="E4" linkIndex="3" dir="r" state="o"/>
    <connection from="F4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_4_0" tl="E4" linkIndex="4" dir="s" state="o"/>
    <connection from="F4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_5_0" tl="E4" linkIndex="5" dir="l" state="o"/>
    <connection from="F4F3" to="F3E3" fromLane="0" toLane="0" via=":F3_0_0" tl="F3" linkIndex="0" dir="r" state="O"/>
    <connection from="F4F3" to="F3F2" fromLane="0" toLane="0" via=":F3_1_0" tl="F3" linkIndex="1" dir="s" state="O"/>
    <connection from="F4F3" to="F3G3" fromLane="0" toLane="0" via=":F3_2_0" tl="F3" linkIndex="2" dir="l" state="o"/>
    <connection from="F4F5" to="F5G5" fromLane="0" toLane="0" via=":F5_6_0" tl="F5" linkIndex="6" dir="r" state="O"/>
    <connection from="F4F5" to="F5F6" fromLane="0" toLane="0" via=":F5_7_0" tl="F5" linkIndex="7" dir="s" state="O"/>
    <connection from="F4F5" to="F5E5" fromLane="0" toLane="0" via=":F5_8_0" tl="F5" linkIndex="8" dir="l" state="o"/>
    <connection from="F4G4" to="G4G3" fromLane="0" toLane="0" via=":G4_9_0" tl="G4" linkIndex="9" dir="r" state="o"/>
    <connection from="F4G4" to="G4H4" fromLane="0" toLane="0" via=":G4_10_0" tl="G4" linkIndex="10" dir="s" state="o"/>
    <connection from="F4G4" to="G4G5" fromLane="0" toLane="0" via=":G4_11_0" tl="G4" linkIndex="11" dir="l" state="o"/>
    <connection from="F5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_3_0" tl="E5" linkIndex="3" dir="r" state="o"/>
    <connection from="F5E5" to="E5D5" fromLane="0" toLane="0" via=":E5_4_0" tl="E5" linkIndex="4" dir="s" state="o"/>
    <connection from="F5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_5_0" tl="E5" linkIndex="5" dir="l" state="o"/>
    <connection from="F5F4" to="F4E4" fromLane="0" toLane="0" via=":F4_0_0" tl="F4" linkIndex="0" dir="r" state="O"/>
    <connection from="F5F4" to="F4F3" fromLane="0" toLane="0" via=":F4_1_0" tl="F4" linkIndex="1" dir="s" state="O"/>
    <connection from="F5F4" to="F4G4" fromLane="0" toLane="0" via=":F4_2_0" tl="F4" linkIndex="2" dir="l" state="o"/>
    <connection from="F5F6" to="F6G6" fromLane="0" toLane="0" via=":F6_6_0" tl="F6" linkIndex="6" dir="r" state="O"/>
    <connection from="F5F6" to="F6F7" fromLane="0" toLane="0" via=":F6_7_0" tl="F6" linkIndex="7" dir="s" state="O"/>
    <connection from="F5F6" to="F6E6" fromLane="0" toLane="0" via=":F6_8_0" tl="F6" linkIndex="8" dir="l" state="o"/>
    <connection from="F5G5" to="G5G4" fromLane="0" toLane="0" via=":G5_9_0" tl="G5" linkIndex="9" dir="r" state="o"/>
    <connection from="F5G5" to="G5H5" fromLane="0" toLane="0" via=":G5_10_0" tl="G5" linkIndex="10" dir="s" state="o"/>
    <connection from="F5G5" to="G5G6" fromLane="0" toLane="0" via=":G5_11_0" tl="G5" linkIndex="11" dir="l" state="o"/>
    <connection from="F6E6" to="E6E7" fromLane="0" toLane="0" via=":E6_3_0" tl="E6" linkIndex="3" dir="r" state="o"/>
    <connection from="F6E6" to="E6D6" fromLane="0" toLane="0" via=":E6_4_0" tl="E6" linkIndex="4" dir="s" state="o"/>
    <connection from="F6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_5_0" tl="E6" linkIndex="5" dir="l" state="o"/>
    <connection from="F6F5" to="F5E5" fromLane="0" toLane="0" via=":F5_0_0" tl="F5" linkIndex="0" dir="r" state="O"/>
    <connection from="F6F5" to="F5F4" fromLane="0" toLane="0" via=":F5_1_0" tl="F5" linkIndex="1" dir="s" state="O"/>
    <connection from="F6F5" to="F5G5" fromLane="0" toLane="0" via=":F5_2_0" tl="F5" linkIndex="2" dir="l" state="o"/>
    <connection from="F6F7" to="F7G7" fromLane="0" toLane="0" via=":F7_6_0" tl="F7" linkIndex="6" dir="r" state="O"/>
    <connection from="F6F7" to="F7F8" fromLane="0" toLane="0" via=":F7_7_0" tl="F7" linkIndex="7" dir="s" state="O"/>
    <connection from="F6F7" to="F7E7" fromLane="0" toLane="0" via=":F7_8_0" tl="F7" linkIndex="8" dir="l" state="o"/>
    <connection from="F6G6" to="G6G5" fromLane="0" toLane="0" via=":G6_9_0" tl="G6" linkIndex="9" dir="r" state="o"/>
    <connection from="F6G6" to="G6H6" fromLane="0" toLane="0" via=":G6_10_0" tl="G6" linkIndex="10" dir="s" state="o"/>
    <connection from="F6G6" to="G6G7" fromLane="0" toLane="0" via=":G6_11_0" tl="G6" linkIndex="11" dir="l" state="o"/>
    <connection from="F7E7" to="E7E8" fromLane="0" toLane="0" via=":E7_3_0" tl="E7" linkIndex="3" dir="r" state="o"/>
    <connection from="F7E7" to="E7D7" fromLane="0" toLane="0" via=":E7_4_0" tl="E7" linkIndex="4" dir="s" state="o"/>
    <connection from="F7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_5_0" tl="E7" linkIndex="5" dir="l" state="o"/>
    <connection from="F7F6" to="F6E6" fromLane="0" toLane="0" via=":F6_0_0" tl="F6" linkIndex="0" dir="r" state="O"/>
    <connection from="F7F6" to="F6F5" fromLane="0" toLane="0" via=":F6_1_0" tl="F6" linkIndex="1" dir="s" state="O"/>
    <connection from="F7F6" to="F6G6" fromLane="0" toLane="0" via=":F6_2_0" tl="F6" linkIndex="2" dir="l" state="o"/>
    <connection from="F7F8" to="F8G8" fromLane="0" toLane="0" via=":F8_6_0" tl="F8" linkIndex="6" dir="r" state="O"/>
    <connection from="F7F8" to="F8F9" fromLane="0" toLane="0" via=":F8_7_0" tl="F8" linkIndex="7" dir="s" state="O"/>
    <connection from="F7F8" to="F8E8" fromLane="0" toLane="0" via=":F8_8_0" tl="F8" linkIndex="8" dir="l" state="o"/>
    <connection from="F7G7" to="G7G6" fromLane="0" toLane="0" via=":G7_9_0" tl="G7" linkIndex="9" dir="r" state="o"/>
    <connection from="F7G7" to="G7H7" fromLane="0" toLane="0" via=":G7_10_0" tl="G7" linkIndex="10" dir="s" state="o"/>
    <connection from="F7G7" to="G7G8" fromLane="0" toLane="0" via=":G7_11_0" tl="G7" linkIndex="11" dir="l" state="o"/>
    <connection from="F8E8" to="E8E9" fromLane="0" toLane="0" via=":E8_3_0" tl="E8" linkIndex="3" dir="r" state="o"/>
    <connection from="F8E8" to="E8D8" fromLane="0" toLane="0" via=":E8_4_0" tl="E8" linkIndex="4" dir="s" state="o"/>
    <connection from="F8E8" to="E8E7" fromLane="0" toLane="0" via=":E8_5_0" tl="E8" linkIndex="5" dir="l" state="o"/>
    <connection from="F8F7" to="F7E7" fromLane="0" toLane="0" via=":F7_0_0" tl="F7" linkIndex="0" dir="r" state="O"/>
    <connection from="F8F7" to="F7F6" fromLane="0" toLane="0" via=":F7_1_0" tl="F7" linkIndex="1" dir="s" state="O"/>
    <connection from="F8F7" to="F7G7" fromLane="0" toLane="0" via=":F7_2_0" tl="F7" linkIndex="2" dir="l" state="o"/>
    <connection from="F8F9" to="F9G9" fromLane="0" toLane="0" via=":F9_2_0" tl="F9" linkIndex="2" dir="r" state="o"/>
    <connection from="F8F9" to="F9E9" fromLane="0" toLane="0" via=":F9_3_0" tl="F9" linkIndex="3" dir="l" state="o"/>
    <connection from="F8G8" to="G8G7" fromLane="0" toLane="0" via=":G8_9_0" tl="G8" linkIndex="9" dir="r" state="o"/>
    <connection from="F8G8" to="G8H8" fromLane="0" toLane="0" via=":G8_10_0" tl="G8" linkIndex="10" dir="s" state="o"/>
    <connection from="F8G8" to="G8G9" fromLane="0" toLane="0" via=":G8_11_0" tl="G8" linkIndex="11" dir="l" state="o"/>
    <connection from="F9E9" to="E9D9" fromLane="0" toLane="0" via=":E9_0_0" tl="E9" linkIndex="0" dir="s" state="O"/>
    <connection from="F9E9" to="E9E8" fromLane="0" toLane="0" via=":E9_1_0" tl="E9" linkIndex="1" dir="l" state="o"/>
    <connection from="F9F8" to="F8E8" fromLane="0" toLane="0" via=":F8_0_0" tl="F8" linkIndex="0" dir="r" state="O"/>
    <connection from="F9F8" to="F8F7" fromLane="0" toLane="0" via=":F8_1_0" tl="F8" linkIndex="1" dir="s" state="O"/>
    <connection from="F9F8" to="F8G8" fromLane="0" toLane="0" via=":F8_2_0" tl="F8" linkIndex="2" dir="l" state="o"/>
    <connection from="F9G9" to="G9G8" fromLane="0" toLane="0" via=":G9_4_0" tl="G9" linkIndex="4" dir="r" state="O"/>
    <connection from="F9G9" to="G9H9" fromLane="0" toLane="0" via=":G9_5_0" tl="G9" linkIndex="5" dir="s" state="O"/>
    <connection from="G0F0" to="F0F1" fromLane="0" toLane="0" via=":F0_2_0" tl="F0" linkIndex="2" dir="r" state="O"/>
    <connection from="G0F0" to="F0E0" fromLane="0" toLane="0" via=":F0_3_0" tl="F0" linkIndex="3" dir="s" state="O"/>
    <connection from="G0G1" to="G1H1" fromLane="0" toLane="0" via=":G1_6_0" tl="G1" linkIndex="6" dir="r" state="O"/>
    <connection from="G0G1" to="G1G2" fromLane="0" toLane="0" via=":G1_7_0" tl="G1" linkIndex="7" dir="s" state="O"/>
    <connection from="G0G1" to="G1F1" fromLane="0" toLane="0" via=":G1_8_0" tl="G1" linkIndex="8" dir="l" state="o"/>
    <connection from="G0H0" to="H0I0" fromLane="0" toLane="0" via=":H0_4_0" tl="H0" linkIndex="4" dir="s" state="O"/>
    <connection from="G0H0" to="H0H1" fromLane="0" toLane="0" via=":H0_5_0" tl="H0" linkIndex="5" dir="l" state="o"/>
    <connection from="G1F1" to="F1F2" fromLane="0" toLane="0" via=":F1_3_0" tl="F1" linkIndex="3" dir="r" state="o"/>
    <connection from="G1F1" to="F1E1" fromLane="0" toLane="0" via=":F1_4_0" tl="F1" linkIndex="4" dir="s" state="o"/>
    <connection from="G1F1" to="F1F0" fromLane="0" toLane="0" via=":F1_5_0" tl="F1" linkIndex="5" dir="l" state="o"/>
    <connection from="G1G0" to="G0F0" fromLane="0" toLane="0" via=":G0_0_0" tl="G0" linkIndex="0" dir="r" state="o"/>
    <connection from="G1G0" to="G0H0" fromLane="0" toLane="0" via=":G0_1_0" tl="G0" linkIndex="1" dir="l" state="o"/>
    <connection from="G1G2" to="G2H2" fromLane="0" toLane="0" via=":G2_6_0" tl="G2" linkIndex="6" dir="r" state="O"/>
    <connection from="G1G2" to="G2G3" fromLane="0" toLane="0" via=":G2_7_0" tl="G2" linkIndex="7" dir="s" state="O"/>
    <connection from="G1G2" to="G2F2" fromLane="0" toLane="0" via=":G2_8_0" tl="G2" linkIndex="8" dir="l" state="o"/>
    <connection from="G1H1" to="H1H0" fromLane="0" toLane="0" via=":H1_9_0" tl="H1" linkIndex="9" dir="r" state="o"/>
    <connection from="G1H1" to="H1I1" fromLane="0" toLane="0" via=":H1_10_0" tl="H1" linkIndex="10" dir="s" state="o"/>
    <connection from="G1H1" to="H1H2" fromLane="0" toLane="0" via=":H1_11_0" tl="H1" linkIndex="11" dir="l" state="o"/>
    <connection from="G2F2" to="F2F3" fromLane="0" toLane="0" via=":F2_3_0" tl="F2" linkIndex="3" dir="r" state="o"/>
    <connection from="G2F2" to="F2E2" fromLane="0" toLane="0" via=":F2_4_0" tl="F2" linkIndex="4" dir="s" state="o"/>
    <connection from="G2F2" to="F2F1" fromLane="0" toLane="0" via=":F2_5_0" tl="F2" linkIndex="5" dir="l" state="o"/>
    <connection from="G2G1" to="G1F1" fromLane="0" toLane="0" via=":G1_0_0" tl="G1" linkIndex="0" dir="r" state="O"/>
    <connection from="G2G1" to="G1G0" fromLane="0" toLane="0" via=":G1_1_0" tl="G1" linkIndex="1" dir="s" state="O"/>
    <connection from="G2G1" to="G1H1" fromLane="0" toLane="0" via=":G1_2_0" tl="G1" linkIndex="2" dir="l" state="o"/>
    <connection from="G2G3" to="G3H3" fromLane="0" toLane="0" via=":G3_6_0" tl="G3" linkIndex="6" dir="r" state="O"/>
    <connection from="G2G3" to="G3G4" fromLane="0" toLane="0" via=":G3_7_0" tl="G3" linkIndex="7" dir="s" state="O"/>
    <connection from="G2G3" to="G3F3" fromLane="0" toLane="0" via=":G3_8_0" tl="G3" linkIndex="8" dir="l" state="o"/>
    <connection from="G2H2" to="H2H1" fromLane="0" toLane="0" via=":H2_9_0" tl="H2" linkIndex="9" dir="r" state="o"/>
    <connection from="G2H2" to="H2I2" fromLane="0" toLane="0" via=":H2_10_0" tl="H2" linkIndex="10" dir="s" state="o"/>
    <connection from="G2H2" to="H2H3" fromLane="0" toLane="0" via=":H2_11_0" tl="H2" linkIndex="11" dir="l" state="o"/>
    <connection from="G3F3" to="F3F4" fromLane="0" toLane="0" via=":F3_3_0" tl="F3" linkIndex="3" dir="r" state="o"/>
    <connection from="G3F3" to="F3E3" fromLane="0" toLane="0" via=":F3_4_0" tl="F3" linkIndex="4" dir="s" state="o"/>
    <connection from="G3F3" to="F3F2" fromLane="0" toLane="0" via=":F3_5_0" tl="F3" linkIndex="5" dir="l" state="o"/>
    <connection from="G3G2" to="G2F2" fromLane="0" toLane="0" via=":G2_0_0" tl="G2" linkIndex="0" dir="r" state="O"/>
    <connection from="G3G2" to="G2G1" fromLane="0" toLane="0" via=":G2_1_0" tl="G2" linkIndex="1" dir="s" state="O"/>
    <connection from="G3G2" to="G2H2" fromLane="0" toLane="0" via=":G2_2_0" tl="G2" linkIndex="2" dir="l" state="o"/>
    <connection from="G3G4" to="G4H4" fromLane="0" toLane="0" via=":G4_6_0" tl="G4" linkIndex="6" dir="r" state="O"/>
    <connection from="G3G4" to="G4G5" fromLane="0" toLane="0" via=":G4_7_0" tl="G4" linkIndex="7" dir="s" state="O"/>
    <connection from="G3G4" to="G4F4" fromLane="0" toLane="0" via=":G4_8_0" tl="G4" linkIndex="8" dir="l" state="o"/>
    <connection from="G3H3" to="H3H2" fromLane="0" toLane="0" via=":H3_9_0" tl="H3" linkIndex="9" dir="r" state="o"/>
    <connection from="G3H3" to="H3I3" fromLane="0" toLane="0" via=":H3_10_0" tl="H3" linkIndex="10" dir="s" state="o"/>
    <connection from="G3H3" to="H3H4" fromLane="0" toLane="0" via=":H3_11_0" tl="H3" linkIndex="11" dir="l" state="o"/>
    <connection from="G4F4" to="F4F5" fromLane="0" toLane="0" via=":F4_3_0" tl="F4" linkIndex="3" dir="r" state="o"/>
    <connection from="G4F4" to="F4E4" fromLane="0" toLane="0" via=":F4_4_0" tl="F4" linkIndex="4" dir="s" state="o"/>
    <connection from="G4F4" to="F4F3" fromLane="0" toLane="0" via=":F4_5_0" tl="F4" linkIndex="5" dir="l" state="o"/>
    <connection from="G4G3" to="G3F3" fromLane="0" toLane="0" via=":G3_0_0" tl="G3" linkIndex="0" dir="r" state="O"/>
    <connection from="G4G3" to="G3G2" fromLane="0" toLane="0" via=":G3_1_0" tl="G3" linkIndex="1" dir="s" state="O"/>
    <connection from="G4G3" to="G3H3" fromLane="0" toLane="0" via=":G3_2_0" tl="G3" linkIndex="2" dir="l" state="o"/>
    <connection from="G4G5" to="G5H5" fromLane="0" toLane="0" via=":G5_6_0" tl="G5" linkIndex="6" dir="r" state="O"/>
    <connection from="G4G5" to="G5G6" fromLane="0" toLane="0" via=":G5_7_0" tl="G5" linkIndex="7" dir="s" state="O"/>
    <connection from="G4G5" to="G5F5" fromLane="0" toLane="0" via=":G5_8_0" tl="G5" linkIndex="8" dir="l" state="o"/>
    <connection from="G4H4" to="H4H3" fromLane="0" toLane="0" via=":H4_9_0" tl="H4" linkIndex="9" dir="r" state="o"/>
    <connection from="G4H4" to="H4I4" fromLane="0" toLane="0" via=":H4_10_0" tl="H4" linkIndex="10" dir="s" state="o"/>
    <connection from="G4H4" to="H4H5" fromLane="0" toLane="0" via=":H4_11_0" tl="H4" linkIndex="11" dir="l" state="o"/>
    <connection from="G5F5" to="F5F6" fromLane="0" toLane="0" via=":F5_3_0" tl="F5" linkIndex="3" dir="r" state="o"/>
    <connection from="G5F5" to="F5E5" fromLane="0" toLane="0" via=":F5_4_0" tl="F5" linkIndex="4" dir="s" state="o"/>
    <connection from="G5F5" to="F5F4" fromLane="0" toLane="0" via=":F5_5_0" tl="F5" linkIndex="5" dir="l" state="o"/>
    <connection from="G5G4" to="G4F4" fromLane="0" toLane="0" via=":G4_0_0" tl="G4" linkIndex="0" dir="r" state="O"/>
    <connection from="G5G4" to="G4G3" fromLane="0" toLane="0" via=":G4_1_0" tl="G4" linkIndex="1" dir="s" state="O"/>
    <connection from="G5G4" to="G4H4" fromLane="0" toLane="0" via=":G4_2_0" tl="G4" linkIndex="2" dir="l" state="o"/>
    <connection from="G5G6" to="G6H6" fromLane="0" toLane="0" via=":G6_6_0" tl="G6" linkIndex="6" dir="r" state="O"/>
    <connection from="G5G6" to="G6G7" fromLane="0" toLane="0" via=":G6_7_0" tl="G6" linkIndex="7" dir="s" state="O"/>
    <connection from="G5G6" to="G6F6" fromLane="0" toLane="0" via=":G6_8_0" tl="G6" linkIndex="8" dir="l" state="o"/>
    <connection from="G5H5" to="H5H4" fromLane="0" toLane="0" via=":H5_9_0" tl="H5" linkIndex="9" dir="r" state="o"/>
    <connection from="G5H5" to="H5I5" fromLane="0" toLane="0" via=":H5_10_0" tl="H5" linkIndex="10" dir="s" state="o"/>
    <connection from="G5H5" to="H5H6" fromLane="0" toLane="0" via=":H5_11_0" tl="H5" linkIndex="11" dir="l" state="o"/>
    <connection from="G6F6" to="F6F7" fromLane="0" toLane="0" via=":F6_3_0" tl="F6" linkIndex="3" dir="r" state="o"/>
    <connection from="G6F6" to="F6E6" fromLane="0" toLane="0" via=":F6_4_0" tl="F6" linkIndex="4" dir="s" state="o"/>
    <connection from="G6F6" to="F6F5" fromLane="0" toLane="0" via=":F6_5_0" tl="F6" linkIndex="5" dir="l" state="o"/>
    <connection from="G6G5" to="G5F5" fromLane="0" toLane="0" via=":G5_0_0" tl="G5" linkIndex="0" dir="r" state="O"/>
    <connection from="G6G5" to="G5G4" fromLane="0" toLane="0" via=":G5_1_0" tl="G5" linkIndex="1" dir="s" state="O"/>
    <connection from="G6G5" to="G5H5" fromLane="0" toLane="0" via=":G5_2_0" tl="G5" linkIndex="2" dir="l" state="o"/>
    <connection from="G6G7" to="G7H7" fromLane="0" toLane="0" via=":G7_6_0" tl="G7" linkIndex="6" dir="r" state="O"/>
    <connection from="G6G7" to="G7G8" fromLane="0" toLane="0" via=":G7_7_0" tl="G7" linkIndex="7" dir="s" state="O"/>
    <connection from="G6G7" to="G7F7" fromLane="0" toLane="0" via=":G7_8_0" tl="G7" linkIndex="8" dir="l" state="o"/>
    <connection from="G6H6" to="H6H5" fromLane="0" toLane="0" via=":H6_9_0" tl="H6" linkIndex="9" dir="r" state="o"/>
    <connection from="G6H6" to="H6I6" fromLane="0" toLane="0" via=":H6_10_0" tl="H6" linkIndex="10" dir="s" state="o"/>
    <connection from="G6H6" to="H6H7" fromLane="0" toLane="0" via=":H6_11_0" tl="H6" linkIndex="11" dir="l" state="o"/>
    <connection from="G7F7" to="F7F8" fromLane="0" toLane="0" via=":F7_3_0" tl="F7" linkIndex="3" dir="r" state="o"/>
    <connection from="G7F7" to="F7E7" fromLane="0" toLane="0" via=":F7_4_0" tl="F7" linkIndex="4" dir="s" state="o"/>
    <connection from="G7F7" to="F7F6" fromLane="0" toLane="0" via=":F7_5_0" tl="F7" linkIndex="5" dir="l" state="o"/>
    <connection from="G7G6" to="G6F6" fromLane="0" toLane="0" via=":G6_0_0" tl="G6" linkIndex="0" dir="r" state="O"/>
    <connection from="G7G6" to="G6G5" fromLane="0" toLane="0" via=":G6_1_0" tl="G6" linkIndex="1" dir="s" state="O"/>
    <connection from="G7G6" to="G6H6" fromLane="0" toLane="0" via=":G6_2_0" tl="G6" linkIndex="2" dir="l" state="o"/>
    <connection from="G7G8" to="G8H8" fromLane="0" toLane="0" via=":G8_6_0" tl="G8" linkIndex="6" dir="r" state="O"/>
    <connection from="G7G8" to="G8G9" fromLane="0" toLane="0" via=":G8_7_0" tl="G8" linkIndex="7" dir="s" state="O"/>
    <connection from="G7G8" to="G8F8" fromLane="0" toLane="0" via=":G8_8_0" tl="G8" linkIndex="8" dir="l" state="o"/>
    <connection from="G7H7" to="H7H6" fromLane="0" toLane="0" via=":H7_9_0" tl="H7" linkIndex="9" dir="r" state="o"/>
    <connection from="G7H7" to="H7I7" fromLane="0" toLane="0" via=":H7_10_0" tl="H7" linkIndex="10" dir="s" state="o"/>
    <connection from="G7H7" to="H7H8" fromLane="0" toLane="0" via=":H7_11_0" tl="H7" linkIndex="11" dir="l" state="o"/>
    <connection from="G8F8" to="F8F9" fromLane="0" toLane="0" via=":F8_3_0" tl="F8" linkIndex="3" dir="r" state="o"/>
    <connection from="G8F8" to="F8E8" fromLane="0" toLane="0" via=":F8_4_0" tl="F8" linkIndex="4" dir="s" state="o"/>
    <connection from="G8F8" to="F8F7" fromLane="0" toLane="0" via=":F8_5_0" tl="F8" linkIndex="5" dir="l" state="o"/>
    <connection from="G8G7" to="G7F7" fromLane="0" toLane="0" via=":G7_0_0" tl="G7" linkIndex="0" dir="r" state="O"/>
    <connection from="G8G7" to="G7G6" fromLane="0" toLane="0" via=":G7_1_0" tl="G7" linkIndex="1" dir="s" state="O"/>
    <connection from="G8G7" to="G7H7" fromLane="0" toLane="0" via=":G7_2_0" tl="G7" linkIndex="2" dir="l" state="o"/>
    <connection from="G8G9" to="G9H9" fromLane="0" toLane="0" via=":G9_2_0" tl="G9" linkIndex="2" dir="r" state="o"/>
    <connection from="G8G9" to="G9F9" fromLane="0" toLane="0" via=":G9_3_0" tl="G9" linkIndex="3" dir="l" state="o"/>
    <connection from="G8H8" to="H8H7" fromLane="0" toLane="0" via=":H8_9_0" tl="H8" linkIndex="9" dir="r" state="o"/>
    <connection from="G8H8" to="H8I8" fromLane="0" toLane="0" via=":H8_10_0" tl="H8" linkIndex="10" dir="s" state="o"/>
    <connection from="G8H8" to="H8H9" fromLane="0" toLane="0" via=":H8_11_0" tl="H8" linkIndex="11" dir="l" state="o"/>
    <connection from="G9F9" to="F9E9" fromLane="0" toLane="0" via=":F9_0_0" tl="F9" linkIndex="0" dir="s" state="O"/>
    <connection from="G9F9" to="F9F8" fromLane="0" toLane="0" via=":F9_1_0" tl="F9" linkIndex="1" dir="l" state="o"/>
    <connection from="G9G8" to="G8F8" fromLane="0" toLane="0" via=":G8_0_0" tl="G8" linkIndex="0" dir="r" state="O"/>
    <connection from="G9G8" to="G8G7" fromLane="0" toLane="0" via=":G8_1_0" tl="G8" linkIndex="1" dir="s" state="O"/>
    <connection from="G9G8" to="G8H8" fromLane="0" toLane="0" via=":G8_2_0" tl="G8" linkIndex="2" dir="l" state="o"/>
    <connection from="G9H9" to="H9H8" fromLane="0" toLane="0" via=":H9_4_0" tl="H9" linkIndex="4" dir="r" state="O"/>
    <connection from="G9H9" to="H9I9" fromLane="0" toLane="0" via=":H9_5_0" tl="H9" linkIndex="5" dir="s" state="O"/>
    <connection from="H0G0" to="G0G1" fromLane="0" toLane="0" via=":G0_2_0" tl="G0" linkIndex="2" dir="r" state="O"/>
    <connection from="H0G0" to="G0F0" fromLane="0" toLane="0" via=":G0_3_0" tl="G0" linkIndex="3" dir="s" state="O"/>
    <connection from="H0H1" to="H1I1" fromLane="0" toLane="0" via=":H1_6_0" tl="H1" linkIndex="6" dir="r" state="O"/>
    <connection from="H0H1" to="H1H2" fromLane="0" toLane="0" via=":H1_7_0" tl="H1" linkIndex="7" dir="s" state="O"/>
    <connection from="H0H1" to="H1G1" fromLane="0" toLane="0" via=":H1_8_0" tl="H1" linkIndex="8" dir="l" state="o"/>
    <connection from="H0I0" to="I0J0" fromLane="0" toLane="0" via=":I0_4_0" tl="I0" linkIndex="4" dir="s" state="O"/>
    <connection from="H0I0" to="I0I1" fromLane="0" toLane="0" via=":I0_5_0" tl="I0" linkIndex="5" dir="l" state="o"/>
    <connection from="H1G1" to="G1G2" fromLane="0" toLane="0" via=":G1_3_0" tl="G1" linkIndex="3" dir="r" state="o"/>
    <connection from="H1G1" to="G1F1" fromLane="0" toLane="0" via=":G1_4_0" tl="G1" linkIndex="4" dir="s" state="o"/>
    <connection from="H1G1" to="G1G0" fromLane="0" toLane="0" via=":G1_5_0" tl="G1" linkIndex="5" dir="l" state="o"/>
    <connection from="H1H0" to="H0G0" fromLane="0" toLane="0" via=":H0_0_0" tl="H0" linkIndex="0" dir="r" state="o"/>
    <connection from="H1H0" to="H0I0" fromLane="0" toLane="0" via=":H0_1_0" tl="H0" linkIndex="1" dir="l" state="o"/>
    <connection from="H1H2" to="H2I2" fromLane="0" toLane="0" via=":H2_6_0" tl="H2" linkIndex="6" dir="r" state="O"/>
    <connection from="H1H2" to="H2H3" fromLane="0" toLane="0" via=":H2_7_0" tl="H2" linkIndex="7" dir="s" state="O"/>
    <connection from="H1H2" to="H2G2" fromLane="0" toLane="0" via=":H2_8_0" tl="H2" linkIndex="8" dir="l" state="o"/>
    <connection from="H1I1" to="I1I0" fromLane="0" toLane="0" via=":I1_9_0" tl="I1" linkIndex="9" dir="r" state="o"/>
    <connection from="H1I1" to="I1J1" fromLane="0" toLane="0" via=":I1_10_0" tl="I1" linkIndex="10" dir="s" state="o"/>
    <connection from="H1I1" to="I1I2" fromLane="0" toLane="0" via=":I1_11_0" tl="I1" linkIndex="11" dir="l" state="o"/>
    <connection from="H2G2" to="G2G3" fromLane="0" toLane="0" via=":G2_3_0" tl="G2" linkIndex="3" dir="r" state="o"/>
    <connection from="H2G2" to="G2F2" fromLane="0" toLane="0" via=":G2_4_0" tl="G2" linkIndex="4" dir="s" state="o"/>
    <connection from="H2G2" to="G2G1" fromLane="0" toLane="0" via=":G2_5_0" tl="G2" linkIndex="5" dir="l" state="o"/>
    <connection from="H2H1" to="H1G1" fromLane="0" toLane="0" via=":H1_0_0" tl="H1" linkIndex="0" dir="r" state="O"/>
    <connection from="H2H1" to="H1H0" fromLane="0" toLane="0" via=":H1_1_0" tl="H1" linkIndex="1" dir="s" state="O"/>
    <connection from="H2H1" to="H1I1" fromLane="0" toLane="0" via=":H1_2_0" tl="H1" linkIndex="2" dir="l" state="o"/>
    <connection from="H2H3" to="H3I3" fromLane="0" toLane="0" via=":H3_6_0" tl="H3" linkIndex="6" dir="r" state="O"/>
    <connection from="H2H3" to="H3H4" fromLane="0" toLane="0" via=":H3_7_0" tl="H3" linkIndex="7" dir="s" state="O"/>
    <connection from="H2H3" to="H3G3" fromLane="0" toLane="0" via=":H3_8_0" tl="H3" linkIndex="8" dir="l" state="o"/>
    <connection from="H2I2" to="I2I1" fromLane="0" toLane="0" via=":I2_9_0" tl="I2" linkIndex="9" dir="r" state="o"/>
    <connection from="H2I2" to="I2J2" fromLane="0" toLane="0" via=":I2_10_0" tl="I2" linkIndex="10" dir="s" state="o"/>
    <connection from="H2I2" to="I2I3" fromLane="0" toLane="0" via=":I2_11_0" tl="I2" linkIndex="11" dir="l" state="o"/>
    <connection from="H3G3" to="G3G4" fromLane="0" toLane="0" via=":G3_3_0" tl="G3" linkIndex="3" dir="r" state="o"/>
    <connection from="H3G3" to="G3F3" fromLane="0" toLane="0" via=":G3_4_0" tl="G3" linkIndex="4" dir="s" state="o"/>
    <connection from="H3G3" to="G3G2" fromLane="0" toLane="0" via=":G3_5_0" tl="G3" linkIndex="5" dir="l" state="o"/>
    <connection from="H3H2" to="H2G2" fromLane="0" toLane="0" via=":H2_0_0" tl="H2" linkIndex="0" dir="r" state="O"/>
    <connection from="H3H2" to="H2H1" fromLane="0" toLane="0" via=":H2_1_0" tl="H2" linkIndex="1" dir="s" state="O"/>
    <connection from="H3H2" to="H2I2" fromLane="0" toLane="0" via=":H2_2_0" tl="H2" linkIndex="2" dir="l" state="o"/>
    <connection from="H3H4" to="H4I4" fromLane="0" toLane="0" via=":H4_6_0" tl="H4" linkIndex="6" dir="r" state="O"/>
    <connection from="H3H4" to="H4H5" fromLane="0" toLane="0" via=":H4_7_0" tl="H4" linkIndex="7" dir="s" state="O"/>
    <connection from="H3H4" to="H4G4" fromLane="0" toLane="0" via=":H4_8_0" tl="H4" linkIndex="8" dir="l" state="o"/>
    <connection from="H3I3" to="I3I2" fromLane="0" toLane="0" via=":I3_9_0" tl="I3" linkIndex="9" dir="r" state="o"/>
    <connection from="H3I3" to="I3J3" fromLane="0" toLane="0" via=":I3_10_0" tl="I3" linkIndex="10" dir="s" state="o"/>
    <connection from="H3I3" to="I3I4" fromLane="0" toLane="0" via=":I3_11_0" tl="I3" linkIndex="11" dir="l" state="o"/>
    <connection from="H4G4" to="G4G5" fromLane="0" toLane="0" via=":G4_3_0" tl="G4" linkIndex="3" dir="r" state="o"/>
    <connection from="H4G4" to="G4F4" fromLane="0" toLane="0" via=":G4_4_0" tl="G4" linkIndex="4" dir="s" state="o"/>
    <connection from="H4G4" to="G4G3" fromLane="0" toLane="0" via=":G4_5_0" tl="G4" linkIndex="5" dir="l" state="o"/>
    <connection from="H4H3" to="H3G3" fromLane="0" toLane="0" via=":H3_0_0" tl="H3" linkIndex="0" dir="r" state="O"/>
    <connection from="H4H3" to="H3H2" fromLane="0" toLane="0" via=":H3_1_0" tl="H3" linkIndex="1" dir="s" state="O"/>
    <connection from="H4H3" to="H3I3" fromLane="0" toLane="0" via=":H3_2_0" tl="H3" linkIndex="2" dir="l" state="o"/>
    <connection from="H4H5" to="H5I5" fromLane="0" toLane="0" via=":H5_6_0" tl="H5" linkIndex="6" dir="r" state="O"/>
    <connection from="H4H5" to="H5H6" fromLane="0" toLane="0" via=":H5_7_0" tl="H5" linkIndex="7" dir="s" state="O"/>
    <connection from="H4H5" to="H5G5" fromLane="0" toLane="0" via=":H5_8_0" tl="H5" linkIndex="8" dir="l" state="o"/>
    <connection from="H4I4" to="I4I3" fromLane="0" toLane="0" via=":I4_9_0" tl="I4" linkIndex="9" dir="r" state="o"/>
    <connection from="H4I4" to="I4J4" fromLane="0" toLane="0" via=":I4_10_0" tl="I4" linkIndex="10" dir="s" state="o"/>
    <connection from="H4I4" to="I4I5" fromLane="0" toLane="0" via=":I4_11_0" tl="I4" linkIndex="11" dir="l" state="o"/>
    <connection from="H5G5" to="G5G6" fromLane="0" toLane="0" via=":G5_3_0" tl="G5" linkIndex="3" dir="r" state="o"/>
    <connection from="H5G5" to="G5F5" fromLane="0" toLane="0" via=":G5_4_0" tl="G5" linkIndex="4" dir="s" state="o"/>
    <connection from="H5G5" to="G5G4" fromLane="0" toLane="0" via=":G5_5_0" tl="G5" linkIndex="5" dir="l" state="o"/>
    <connection from="H5H4" to="H4G4" fromLane="0" toLane="0" via=":H4_0_0" tl="H4" linkIndex="0" dir="r" state="O"/>
    <connection from="H5H4" to="H4H3" fromLane="0" toLane="0" via=":H4_1_0" tl="H4" linkIndex="1" dir="s" state="O"/>
    <connection from="H5H4" to="H4I4" fromLane="0" toLane="0" via=":H4_2_0" tl="H4" linkIndex="2" dir="l" state="o"/>
    <connection from="H5H6" to="H6I6" fromLane="0" toLane="0" via=":H6_6_0" tl="H6" linkIndex="6" dir="r" state="O"/>
    <connection from="H5H6" to="H6H7" fromLane="0" toLane="0" via=":H6_7_0" tl="H6" linkIndex="7" dir="s" state="O"/>
    <connection from="H5H6" to="H6G6" fromLane="0" toLane="0" via=":H6_8_0" tl="H6" linkIndex="8" dir="l" state="o"/>
    <connection from="H5I5" to="I5I4" fromLane="0" toLane="0" via=":I5_9_0" tl="I5" linkIndex="9" dir="r" state="o"/>
    <connection from="H5I5" to="I5J5" fromLane="0" toLane="0" via=":I5_10_0" tl="I5" linkIndex="10" dir="s" state="o"/>
    <connection from="H5I5" to="I5I6" fromLane="0" toLane="0" via=":I5_11_0" tl="I5" linkIndex="11" dir="l" state="o"/>
    <connection from="H6G6" to="G6G7" fromLane="0" toLane="0" via=":G6_3_0" tl="G6" linkIndex="3" dir="r" state="o"/>
    <connection from="H6G6" to="G6F6" fromLane="0" toLane="0" via=":G6_4_0" tl="G6" linkIndex="4" dir="s" state="o"/>
    <connection from="H6G6" to="G6G5" fromLane="0" toLane="0" via=":G6_5_0" tl="G6" linkIndex="5" dir="l" state="o"/>
    <connection from="H6H5" to="H5G5" fromLane="0" toLane="0" via=":H5_0_0" tl="H5" linkIndex="0" dir="r" state="O"/>
    <connection from="H6H5" to="H5H4" fromLane="0" toLane="0" via=":H5_1_0" tl="H5" linkIndex="1" dir="s" state="O"/>
    <connection from="H6H5" to="H5I5" fromLane="0" toLane="0" via=":H5_2_0" tl="H5" linkIndex="2" dir="l" state="o"/>
    <connection from="H6H7" to="H7I7" fromLane="0" toLane="0" via=":H7_6_0" tl="H7" linkIndex="6" dir="r" state="O"/>
    <connection from="H6H7" to="H7H8" fromLane="0" toLane="0" via=":H7_7_0" tl="H7" linkIndex="7" dir="s" state="O"/>
    <connection from="H6H7" to="H7G7" fromLane="0" toLane="0" via=":H7_8_0" tl="H7" linkIndex="8" dir="l" state="o"/>
    <connection from="H6I6" to="I6I5" fromLane="0" toLane="0" via=":I6_9_0" tl="I6" linkIndex="9" dir="r" state="o"/>
    <connection from="H6I6" to="I6J6" fromLane="0" toLane="0" via=":I6_10_0" tl="I6" linkIndex="10" dir="s" state="o"/>
    <connection from="H6I6" to="I6I7" fromLane="0" toLane="0" via=":I6_11_0" tl="I6" linkIndex="11" dir="l" state="o"/>
    <connection from="H7G7" to="G7G8" fromLane="0" toLane="0" via=":G7_3_0" tl="G7" linkIndex="3" dir="r" state="o"/>
    <connection from="H7G7" to="G7F7" fromLane="0" toLane="0" via=":G7_4_0" tl="G7" linkIndex="4" dir="s" state="o"/>
    <connection from="H7G7" to="G7G6" fromLane="0" toLane="0" via=":G7_5_0" tl="G7" linkIndex="5" dir="l" state="o"/>
    <connection from="H7H6" to="H6G6" fromLane="0" toLane="0" via=":H6_0_0" tl="H6" linkIndex="0" dir="r" state="O"/>
    <connection from="H7H6" to="H6H5" fromLane="0" toLane="0" via=":H6_1_0" tl="H6" linkIndex="1" dir="s" state="O"/>
    <connection from="H7H6" to="H6I6" fromLane="0" toLane="0" via=":H6_2_0" tl="H6" linkIndex="2" dir="l" state="o"/>
    <connection from="H7H8" to="H8I8" fromLane="0" toLane="0" via=":H8_6_0" tl="H8" linkIndex="6" dir="r" state="O"/>
    <connection from="H7H8" to="H8H9" fromLane="0" toLane="0" via=":H8_7_0" tl="H8" linkIndex="7" dir="s" state="O"/>
    <connection from="H7H8" to="H8G8" fromLane="0" toLane="0" via=":H8_8_0" tl="H8" linkIndex="8" dir="l" state="o"/>
    <connection from="H7I7" to="I7I6" fromLane="0" toLane="0" via=":I7_9_0" tl="I7" linkIndex="9" dir="r" state="o"/>
    <connection from="H7I7" to="I7J7" fromLane="0" toLane="0" via=":I7_10_0" tl="I7" linkIndex="10" dir="s" state="o"/>
    <connection from="H7I7" to="I7I8" fromLane="0" toLane="0" via=":I7_11_0" tl="I7" linkIndex="11" dir="l" state="o"/>
    <connection from="H8G8" to="G8G9" fromLane="0" toLane="0" via=":G8_3_0" tl="G8" linkIndex="3" dir="r" state="o"/>
    <connection from="H8G8" to="G8F8" fromLane="0" toLane="0" via=":G8_4_0" tl="G8" linkIndex="4" dir="s" state="o"/>
    <connection from="H8G8" to="G8G7" fromLane="0" toLane="0" via=":G8_5_0" tl="G8" linkIndex="5" dir="l" state="o"/>
    <connection from="H8H7" to="H7G7" fromLane="0" toLane="0" via=":H7_0_0" tl="H7" linkIndex="0" dir="r" state="O"/>
    <connection from="H8H7" to="H7H6" fromLane="0" toLane="0" via=":H7_1_0" tl="H7" linkIndex="1" dir="s" state="O"/>
    <connection from="H8H7" to="H7I7" fromLane="0" toLane="0" via=":H7_2_0" tl="H7" linkIndex="2" dir="l" state="o"/>
    <connection from="H8H9" to="H9I9" fromLane="0" toLane="0" via=":H9_2_0" tl="H9" linkIndex="2" dir="r" state="o"/>
    <connection from="H8H9" to="H9G9" fromLane="0" toLane="0" via=":H9_3_0" tl="H9" linkIndex="3" dir="l" state="o"/>
    <connection from="H8I8" to="I8I7" fromLane="0" toLane="0" via=":I8_9_0" tl="I8" linkIndex="9" dir="r" state="o"/>
    <connection from="H8I8" to="I8J8" fromLane="0" toLane="0" via=":I8_10_0" tl="I8" linkIndex="10" dir="s" state="o"/>
    <connection from="H8I8" to="I8I9" fromLane="0" toLane="0" via=":I8_11_0" tl="I8" linkIndex="11" dir="l" state="o"/>
    <connection from="H9G9" to="G9F9" fromLane="0" toLane="0" via=":G9_0_0" tl="G9" linkIndex="0" dir="s" state="O"/>
    <connection from="H9G9" to="G9G8" fromLane="0" toLane="0" via=":G9_1_0" tl="G9" linkIndex="1" dir="l" state="o"/>
    <connection from="H9H8" to="H8G8" fromLane="0" toLane="0" via=":H8_0_0" tl="H8" linkIndex="0" dir="r" state="O"/>
    <connection from="H9H8" to="H8H7" fromLane="0" toLane="0" via=":H8_1_0" tl="H8" linkIndex="1" dir="s" state="O"/>
    <connection from="H9H8" to="H8I8" fromLane="0" toLane="0" via=":H8_2_0" tl="H8" linkIndex="2" dir="l" state="o"/>
    <connection from="H9I9" to="I9I8" fromLane="0" toLane="0" via=":I9_4_0" tl="I9" linkIndex="4" dir="r" state="O"/>
    <connection from="H9I9" to="I9J9" fromLane="0" toLane="0" via=":I9_5_0" tl="I9" linkIndex="5" dir="s" state="O"/>
    <connection from="I0H0" to="H0H1" fromLane="0" toLane="0" via=":H0_2_0" tl="H0" linkIndex="2" dir="r" state="O"/>
    <connection from="I0H0" to="H0G0" fromLane="0" toLane="0" via=":H0_3_0" tl="H0" linkIndex="3" dir="s" state="O"/>
    <connection from="I0I1" to="I1J1" fromLane="0" toLane="0" via=":I1_6_0" tl="I1" linkIndex="6" dir="r" state="O"/>
    <connection from="I0I1" to="I1I2" fromLane="0" toLane="0" via=":I1_7_0" tl="I1" linkIndex="7" dir="s" state="O"/>
    <connection from="I0I1" to="I1H1" fromLane="0" toLane="0" via=":I1_8_0" tl="I1" linkIndex="8" dir="l" state="o"/>
    <connection from="I0J0" to="J0J1" fromLane="0" toLane="0" via=":J0_1_0" tl="J0" linkIndex="1" dir="l" state="O"/>
    <connection from="I1H1" to="H1H2" fromLane="0" toLane="0" via=":H1_3_0" tl="H1" linkIndex="3" dir="r" state="o"/>
    <connection from="I1H1" to="H1G1" fromLane="0" toLane="0" via=":H1_4_0" tl="H1" linkIndex="4" dir="s" state="o"/>
    <connection from="I1H1" to="H1H0" fromLane="0" toLane="0" via=":H1_5_0" tl="H1" linkIndex="5" dir="l" state="o"/>
    <connection from="I1I0" to="I0H0" fromLane="0" toLane="0" via=":I0_0_0" tl="I0" linkIndex="0" dir="r" state="o"/>
    <connection from="I1I0" to="I0J0" fromLane="0" toLane="0" via=":I0_1_0" tl="I0" linkIndex="1" dir="l" state="o"/>
    <connection from="I1I2" to="I2J2" fromLane="0" toLane="0" via=":I2_6_0" tl="I2" linkIndex="6" dir="r" state="O"/>
    <connection from="I1I2" to="I2I3" fromLane="0" toLane="0" via=":I2_7_0" tl="I2" linkIndex="7" dir="s" state="O"/>
    <connection from="I1I2" to="I2H2" fromLane="0" toLane="0" via=":I2_8_0" tl="I2" linkIndex="8" dir="l" state="o"/>
    <connection from="I1J1" to="J1J0" fromLane="0" toLane="0" via=":J1_4_0" tl="J1" linkIndex="4" dir="r" state="o"/>
    <connection from="I1J1" to="J1J2" fromLane="0" toLane="0" via=":J1_5_0" tl="J1" linkIndex="5" dir="l" state="o"/>
    <connection from="I2H2" to="H2H3" fromLane="0" toLane="0" via=":H2_3_0" tl="H2" linkIndex="3" dir="r" state="o"/>
    <connection from="I2H2" to="H2G2" fromLane="0" toLane="0" via=":H2_4_0" tl="H2" linkIndex="4" dir="s" state="o"/>
    <connection from="I2H2" to="H2H1" fromLane="0" toLane="0" via=":H2_5_0" tl="H2" linkIndex="5" dir="l" state="o"/>
    <connection from="I2I1" to="I1H1" fromLane="0" toLane="0" via=":I1_0_0" tl="I1" linkIndex="0" dir="r" state="O"/>
    <connection from="I2I1" to="I1I0" fromLane="0" toLane="0" via=":I1_1_0" tl="I1" linkIndex="1" dir="s" state="O"/>
    <connection from="I2I1" to="I1J1" fromLane="0" toLane="0" via=":I1_2_0" tl="I1" linkIndex="2" dir="l" state="o"/>
    <connection from="I2I3" to="I3J3" fromLane="0" toLane="0" via=":I3_6_0" tl="I3" linkIndex="6" dir="r" state="O"/>
    <connection from="I2I3" to="I3I4" fromLane="0" toLane="0" via=":I3_7_0" tl="I3" linkIndex="7" dir="s" state="O"/>
    <connection from="I2I3" to="I3H3" fromLane="0" toLane="0" via=":I3_8_0" tl="I3" linkIndex="8" dir="l" state="o"/>
    <connection from="I2J2" to="J2J1" fromLane="0" toLane="0" via=":J2_4_0" tl="J2" linkIndex="4" dir="r" state="o"/>
    <connection from="I2J2" to="J2J3" fromLane="0" toLane="0" via=":J2_5_0" tl="J2" linkIndex="5" dir="l" state="o"/>
    <connection from="I3H3" to="H3H4" fromLane="0" toLane="0" via=":H3_3_0" tl="H3" linkIndex="3" dir="r" state="o"/>
    <connection from="I3H3" to="H3G3" fromLane="0" toLane="0" via=":H3_4_0" tl="H3" linkIndex="4" dir="s" state="o"/>
    <connection from="I3H3" to="H3H2" fromLane="0" toLane="0" via=":H3_5_0" tl="H3" linkIndex="5" dir="l" state="o"/>
    <connection from="I3I2" to="I2H2" fromLane="0" toLane="0" via=":I2_0_0" tl="I2" linkIndex="0" dir="r" state="O"/>
    <connection from="I3I2" to="I2I1" fromLane="0" toLane="0" via=":I2_1_0" tl="I2" linkIndex="1" dir="s" state="O"/>
    <connection from="I3I2" to="I2J2" fromLane="0" toLane="0" via=":I2_2_0" tl="I2" linkIndex="2" dir="l" state="o"/>
    <connection from="I3I4" to="I4J4" fromLane="0" toLane="0" via=":I4_6_0" tl="I4" linkIndex="6" dir="r" state="O"/>
    <connection from="I3I4" to="I4I5" fromLane="0" toLane="0" via=":I4_7_0" tl="I4" linkIndex="7" dir="s" state="O"/>
    <connection from="I3I4" to="I4H4" fromLane="0" toLane="0" via=":I4_8_0" tl="I4" linkIndex="8" dir="l" state="o"/>
    <connection from="I3J3" to="J3J2" fromLane="0" toLane="0" via=":J3_4_0" tl="J3" linkIndex="4" dir="r" state="o"/>
    <connection from="I3J3" to="J3J4" fromLane="0" toLane="0" via=":J3_5_0" tl="J3" linkIndex="5" dir="l" state="o"/>
    <connection from="I4H4" to="H4H5" fromLane="0" toLane="0" via=":H4_3_0" tl="H4" linkIndex="3" dir="r" state="o"/>
    <connection from="I4H4" to="H4G4" fromLane="0" toLane="0" via=":H4_4_0" tl="H4" linkIndex="4" dir="s" state="o"/>
    <connection from="I4H4" to="H4H3" fromLane="0" toLane="0" via=":H4_5_0" tl="H4" linkIndex="5" dir="l" state="o"/>
    <connection from="I4I3" to="I3H3" fromLane="0" toLane="0" via=":I3_0_0" tl="I3" linkIndex="0" dir="r" state="O"/>
    <connection from="I4I3" to="I3I2" fromLane="0" toLane="0" via=":I3_1_0" tl="I3" linkIndex="1" dir="s" state="O"/>
    <connection from="I4I3" to="I3J3" fromLane="0" toLane="0" via=":I3_2_0" tl="I3" linkIndex="2" dir="l" state="o"/>
    <connection from="I4I5" to="I5J5" fromLane="0" toLane="0" via=":I5_6_0" tl="I5" linkIndex="6" dir="r" state="O"/>
    <connection from="I4I5" to="I5I6" fromLane="0" toLane="0" via=":I5_7_0" tl="I5" linkIndex="7" dir="s" state="O"/>
    <connection from="I4I5" to="I5H5" fromLane="0" toLane="0" via=":I5_8_0" tl="I5" linkIndex="8" dir="l" state="o"/>
    <connection from="I4J4" to="J4J3" fromLane="0" toLane="0" via=":J4_4_0" tl="J4" linkIndex="4" dir="r" state="o"/>
    <connection from="I4J4" to="J4J5" fromLane="0" toLane="0" via=":J4_5_0" tl="J4" linkIndex="5" dir="l" state="o"/>
    <connection from="I5H5" to="H5H6" fromLane="0" toLane="0" via=":H5_3_0" tl="H5" linkIndex="3" dir="r" state="o"/>
    <connection from="I5H5" to="H5G5" fromLane="0" toLane="0" via=":H5_4_0" tl="H5" linkIndex="4" dir="s" state="o"/>
    <connection from="I5H5" to="H5H4" fromLane="0" toLane="0" via=":H5_5_0" tl="H5" linkIndex="5" dir="l" state="o"/>
    <connection from="I5I4" to="I4H4" fromLane="0" toLane="0" via=":I4_0_0" tl="I4" linkIndex="0" dir="r" state="O"/>
    <connection from="I5I4" to="I4I3" fromLane="0" toLane="0" via=":I4_1_0" tl="I4" linkIndex="1" dir="s" state="O"/>
    <connection from="I5I4" to="I4J4" fromLane="0" toLane="0" via=":I4_2_0" tl="I4" linkIndex="2" dir="l" state="o"/>
    <connection from="I5I6" to="I6J6" fromLane="0" toLane="0" via=":I6_6_0" tl="I6" linkIndex="6" dir="r" state="O"/>
    <connection from="I5I6" to="I6I7" fromLane="0" toLane="0" via=":I6_7_0" tl="I6" linkIndex="7" dir="s" state="O"/>
    <connection from="I5I6" to="I6H6" fromLane="0" toLane="0" via=":I6_8_0" tl="I6" linkIndex="8" dir="l" state="o"/>
    <connection from="I5J5" to="J5J4" fromLane="0" toLane="0" via=":J5_4_0" tl="J5" linkIndex="4" dir="r" state="o"/>
    <connection from="I5J5" to="J5J6" fromLane="0" toLane="0" via=":J5_5_0" tl="J5" linkIndex="5" dir="l" state="o"/>
    <connection from="I6H6" to="H6H7" fromLane="0" toLane="0" via=":H6_3_0" tl="H6" linkIndex="3" dir="r" state="o"/>
    <connection from="I6H6" to="H6G6" fromLane="0" toLane="0" via=":H6_4_0" tl="H6" linkIndex="4" dir="s" state="o"/>
    <connection from="I6H6" to="H6H5" fromLane="0" toLane="0" via=":H6_5_0" tl="H6" linkIndex="5" dir="l" state="o"/>
    <connection from="I6I5" to="I5H5" fromLane="0" toLane="0" via=":I5_0_0" tl="I5" linkIndex="0" dir="r" state="O"/>
    <connection from="I6I5" to="I5I4" fromLane="0" toLane="0" via=":I5_1_0" tl="I5" linkIndex="1" dir="s" state="O"/>
    <connection from="I6I5" to="I5J5" fromLane="0" toLane="0" via=":I5_2_0" tl="I5" linkIndex="2" dir="l" state="o"/>
    <connection from="I6I7" to="I7J7" fromLane="0" toLane="0" via=":I7_6_0" tl="I7" linkIndex="6" dir="r" state="O"/>
    <connection from="I6I7" to="I7I8" fromLane="0" toLane="0" via=":I7_7_0" tl="I7" linkIndex="7" dir="s" state="O"/>
    <connection from="I6I7" to="I7H7" fromLane="0" toLane="0" via=":I7_8_0" tl="I7" linkIndex="8" dir="l" state="o"/>
    <connection from="I6J6" to="J6J5" fromLane="0" toLane="0" via=":J6_4_0" tl="J6" linkIndex="4" dir="r" state="o"/>
    <connection from="I6J6" to="J6J7" fromLane="0" toLane="0" via=":J6_5_0" tl="J6" linkIndex="5" dir="l" state="o"/>
    <connection from="I7H7" to="H7H8" fromLane="0" toLane="0" via=":H7_3_0" tl="H7" linkIndex="3" dir="r" state="o"/>
    <connection from="I7H7" to="H7G7" fromLane="0" toLane="0" via=":H7_4_0" tl="H7" linkIndex="4" dir="s" state="o"/>
    <connection from="I7H7" to="H7H6" fromLane="0" toLane="0" via=":H7_5_0" tl="H7" linkIndex="5" dir="l" state="o"/>
    <connection from="I7I6" to="I6H6" fromLane="0" toLane="0" via=":I6_0_0" tl="I6" linkIndex="0" dir="r" state="O"/>
    <connection from="I7I6" to="I6I5" fromLane="0" toLane="0" via=":I6_1_0" tl="I6" linkIndex="1" dir="s" state="O"/>
    <connection from="I7I6" to="I6J6" fromLane="0" toLane="0" via=":I6_2_0" tl="I6" linkIndex="2" dir="l" state="o"/>
    <connection from="I7I8" to="I8J8" fromLane="0" toLane="0" via=":I8_6_0" tl="I8" linkIndex="6" dir="r" state="O"/>
    <connection from="I7I8" to="I8I9" fromLane="0" toLane="0" via=":I8_7_0" tl="I8" linkIndex="7" dir="s" state="O"/>
    <connection from="I7I8" to="I8H8" fromLane="0" toLane="0" via=":I8_8_0" tl="I8" linkIndex="8" dir="l" state="o"/>
    <connection from="I7J7" to="J7J6" fromLane="0" toLane="0" via=":J7_4_0" tl="J7" linkIndex="4" dir="r" state="o"/>
    <connection from="I7J7" to="J7J8" fromLane="0" toLane="0" via=":J7_5_0" tl="J7" linkIndex="5" dir="l" state="o"/>
    <connection from="I8H8" to="H8H9" fromLane="0" toLane="0" via=":H8_3_0" tl="H8" linkIndex="3" dir="r" state="o"/>
    <connection from="I8H8" to="H8G8" fromLane="0" toLane="0" via=":H8_4_0" tl="H8" linkIndex="4" dir="s" state="o"/>
    <connection from="I8H8" to="H8H7" fromLane="0" toLane="0" via=":H8_5_0" tl="H8" linkIndex="5" dir="l" state="o"/>
    <connection from="I8I7" to="I7H7" fromLane="0" toLane="0" via=":I7_0_0" tl="I7" linkIndex="0" dir="r" state="O"/>
    <connection from="I8I7" to="I7I6" fromLane="0" toLane="0" via=":I7_1_0" tl="I7" linkIndex="1" dir="s" state="O"/>
    <connection from="I8I7" to="I7J7" fromLane="0" toLane="0" via=":I7_2_0" tl="I7" linkIndex="2" dir="l" state="o"/>
    <connection from="I8I9" to="I9J9" fromLane="0" toLane="0" via=":I9_2_0" tl="I9" linkIndex="2" dir="r" state="o"/>
    <connection from="I8I9" to="I9H9" fromLane="0" toLane="0" via=":I9_3_0" tl="I9" linkIndex="3" dir="l" state="o"/>
    <connection from="I8J8" to="J8J7" fromLane="0" toLane="0" via=":J8_4_0" tl="J8" linkIndex="4" dir="r" state="o"/>
    <connection from="I8J8" to="J8J9" fromLane="0" toLane="0" via=":J8_5_0" tl="J8" linkIndex="5" dir="l" state="o"/>
    <connection from="I9H9" to="H9G9" fromLane="0" toLane="0" via=":H9_0_0" tl="H9" linkIndex="0" dir="s" state="O"/>
    <connection from="I9H9" to="H9H8" fromLane="0" toLane="0" via=":H9_1_0" tl="H9" linkIndex="1" dir="l" state="o"/>
    <connection from="I9I8" to="I8H8" fromLane="0" toLane="0" via=":I8_0_0" tl="I8" linkIndex="0" dir="r" state="O"/>
    <connection from="I9I8" to="I8I7" fromLane="0" toLane="0" via=":I8_1_0" tl="I8" linkIndex="1" dir="s" state="O"/>
    <connection from="I9I8" to="I8J8" fromLane="0" toLane="0" via=":I8_2_0" tl="I8" linkIndex="2" dir="l" state="o"/>
    <connection from="I9J9" to="J9J8" fromLane="0" toLane="0" via=":J9_1_0" tl="J9" linkIndex="1" dir="r" state="O"/>
    <connection from="J0I0" to="I0I1" fromLane="0" toLane="0" via=":I0_2_0" tl="I0" linkIndex="2" dir="r" state="O"/>
    <connection from="J0I0" to="I0H0" fromLane="0" toLane="0" via=":I0_3_0" tl="I0" linkIndex="3" dir="s" state="O"/>
    <connection from="J0J1" to="J1J2" fromLane="0" toLane="0" via=":J1_2_0" tl="J1" linkIndex="2" dir="s" state="O"/>
    <connection from="J0J1" to="J1I1" fromLane="0" toLane="0" via=":J1_3_0" tl="J1" linkIndex="3" dir="l" state="o"/>
    <connection from="J1I1" to="I1I2" fromLane="0" toLane="0" via=":I1_3_0" tl="I1" linkIndex="3" dir="r" state="o"/>
    <connection from="J1I1" to="I1H1" fromLane="0" toLane="0" via=":I1_4_0" tl="I1" linkIndex="4" dir="s" state="o"/>
    <connection from="J1I1" to="I1I0" fromLane="0" toLane="0" via=":I1_5_0" tl="I1" linkIndex="5" dir="l" state="o"/>
    <connection from="J1J0" to="J0I0" fromLane="0" toLane="0" via=":J0_0_0" tl="J0" linkIndex="0" dir="r" state="O"/>
    <connection from="J1J2" to="J2J3" fromLane="0" toLane="0" via=":J2_2_0" tl="J2" linkIndex="2" dir="s" state="O"/>
    <connection from="J1J2" to="J2I2" fromLane="0" toLane="0" via=":J2_3_0" tl="J2" linkIndex="3" dir="l" state="o"/>
    <connection from="J2I2" to="I2I3" fromLane="0" toLane="0" via=":I2_3_0" tl="I2" linkIndex="3" dir="r" state="o"/>
    <connection from="J2I2" to="I2H2" fromLane="0" toLane="0" via=":I2_4_0" tl="I2" linkIndex="4" dir="s" state="o"/>
    <connection from="J2I2" to="I2I1" fromLane="0" toLane="0" via=":I2_5_0" tl="I2" linkIndex="5" dir="l" state="o"/>
    <connection from="J2J1" to="J1I1" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="O"/>
    <connection from="J2J1" to="J1J0" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="O"/>
    <connection from="J2J3" to="J3J4" fromLane="0" toLane="0" via=":J3_2_0" tl="J3" linkIndex="2" dir="s" state="O"/>
    <connection from="J2J3" to="J3I3" fromLane="0" toLane="0" via=":J3_3_0" tl="J3" linkIndex="3" dir="l" state="o"/>
    <connection from="J3I3" to="I3I4" fromLane="0" toLane="0" via=":I3_3_0" tl="I3" linkIndex="3" dir="r" state="o"/>
    <connection from="J3I3" to="I3H3" fromLane="0" toLane="0" via=":I3_4_0" tl="I3" linkIndex="4" dir="s" state="o"/>
    <connection from="J3I3" to="I3I2" fromLane="0" toLane="0" via=":I3_5_0" tl="I3" linkIndex="5" dir="l" state="o"/>
    <connection from="J3J2" to="J2I2" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="r" state="O"/>
    <connection from="J3J2" to="J2J1" fromLane="0" toLane="0" via=":J2_1_0" tl="J2" linkIndex="1" dir="s" state="O"/>
    <connection from="J3J4" to="J4J5" fromLane="0" toLane="0" via=":J4_2_0" tl="J4" linkIndex="2" dir="s" state="O"/>
    <connection from="J3J4" to="J4I4" fromLane="0" toLane="0" via=":J4_3_0" tl="J4" linkIndex="3" dir="l" state="o"/>
    <connection from="J4I4" to="I4I5" fromLane="0" toLane="0" via=":I4_3_0" tl="I4" linkIndex="3" dir="r" state="o"/>
    <connection from="J4I4" to="I4H4" fromLane="0" toLane="0" via=":I4_4_0" tl="I4" linkIndex="4" dir="s" state="o"/>
    <connection from="J4I4" to="I4I3" fromLane="0" toLane="0" via=":I4_5_0" tl="I4" linkIndex="5" dir="l" state="o"/>
    <connection from="J4J3" to="J3I3" fromLane="0" toLane="0" via=":J3_0_0" tl="J3" linkIndex="0" dir="r" state="O"/>
    <connection from="J4J3" to="J3J2" fromLane="0" toLane="0" via=":J3_1_0" tl="J3" linkIndex="1" dir="s" state="O"/>
    <connection from="J4J5" to="J5J6" fromLane="0" toLane="0" via=":J5_2_0" tl="J5" linkIndex="2" dir="s" state="O"/>
    <connection from="J4J5" to="J5I5" fromLane="0" toLane="0" via=":J5_3_0" tl="J5" linkIndex="3" dir="l" state="o"/>
    <connection from="J5I5" to="I5I6" fromLane="0" toLane="0" via=":I5_3_0" tl="I5" linkIndex="3" dir="r" state="o"/>
    <connection from="J5I5" to="I5H5" fromLane="0" toLane="0" via=":I5_4_0" tl="I5" linkIndex="4" dir="s" state="o"/>
    <connection from="J5I5" to="I5I4" fromLane="0" toLane="0" via=":I5_5_0" tl="I5" linkIndex="5" dir="l" state="o"/>
    <connection from="J5J4" to="J4I4" fromLane="0" toLane="0" via=":J4_0_0" tl="J4" linkIndex="0" dir="r" state="O"/>
    <connection from="J5J4" to="J4J3" fromLane="0" toLane="0" via=":J4_1_0" tl="J4" linkIndex="1" dir="s" state="O"/>
    <connection from="J5J6" to="J6J7" fromLane="0" toLane="0" via=":J6_2_0" tl="J6" linkIndex="2" dir="s" state="O"/>
    <connection from="J5J6" to="J6I6" fromLane="0" toLane="0" via=":J6_3_0" tl="J6" linkIndex="3" dir="l" state="o"/>
    <connection from="J6I6" to="I6I7" fromLane="0" toLane="0" via=":I6_3_0" tl="I6" linkIndex="3" dir="r" state="o"/>
    <connection from="J6I6" to="I6H6" fromLane="0" toLane="0" via=":I6_4_0" tl="I6" linkIndex="4" dir="s" state="o"/>
    <connection from="J6I6" to="I6I5" fromLane="0" toLane="0" via=":I6_5_0" tl="I6" linkIndex="5" dir="l" state="o"/>
    <connection from="J6J5" to="J5I5" fromLane="0" toLane="0" via=":J5_0_0" tl="J5" linkIndex="0" dir="r" state="O"/>
    <connection from="J6J5" to="J5J4" fromLane="0" toLane="0" via=":J5_1_0" tl="J5" linkIndex="1" dir="s" state="O"/>
    <connection from="J6J7" to="J7J8" fromLane="0" toLane="0" via=":J7_2_0" tl="J7" linkIndex="2" dir="s" state="O"/>
    <connection from="J6J7" to="J7I7" fromLane="0" toLane="0" via=":J7_3_0" tl="J7" linkIndex="3" dir="l" state="o"/>
    <connection from="J7I7" to="I7I8" fromLane="0" toLane="0" via=":I7_3_0" tl="I7" linkIndex="3" dir="r" state="o"/>
    <connection from="J7I7" to="I7H7" fromLane="0" toLane="0" via=":I7_4_0" tl="I7" linkIndex="4" dir="s" state="o"/>
    <connection from="J7I7" to="I7I6" fromLane="0" toLane="0" via=":I7_5_0" tl="I7" linkIndex="5" dir="l" state="o"/>
    <connection from="J7J6" to="J6I6" fromLane="0" toLane="0" via=":J6_0_0" tl="J6" linkIndex="0" dir="r" state="O"/>
    <connection from="J7J6" to="J6J5" fromLane="0" toLane="0" via=":J6_1_0" tl="J6" linkIndex="1" dir="s" state="O"/>
    <connection from="J7J8" to="J8J9" fromLane="0" toLane="0" via=":J8_2_0" tl="J8" linkIndex="2" dir="s" state="O"/>
    <connection from="J7J8" to="J8I8" fromLane="0" toLane="0" via=":J8_3_0" tl="J8" linkIndex="3" dir="l" state="o"/>
    <connection from="J8I8" to="I8I9" fromLane="0" toLane="0" via=":I8_3_0" tl="I8" linkIndex="3" dir="r" state="o"/>
    <connection from="J8I8" to="I8H8" fromLane="0" toLane="0" via=":I8_4_0" tl="I8" linkIndex="4" dir="s" state="o"/>
    <connection from="J8I8" to="I8I7" fromLane="0" toLane="0" via=":I8_5_0" tl="I8" linkIndex="5" dir="l" state="o"/>
    <connection from="J8J7" to="J7I7" fromLane="0" toLane="0" via=":J7_0_0" tl="J7" linkIndex="0" dir="r" state="O"/>
    <connection from="J8J7" to="J7J6" fromLane="0" toLane="0" via=":J7_1_0" tl="J7" linkIndex="1" dir="s" state="O"/>
    <connection from="J8J9" to="J9I9" fromLane="0" toLane="0" via=":J9_0_0" tl="J9" linkIndex="0" dir="l" state="O"/>
    <connection from="J9I9" to="I9H9" fromLane="0" toLane="0" via=":I9_0_0" tl="I9" linkIndex="0" dir="s" state="O"/>
    <connection from="J9I9" to="I9I8" fromLane="0" toLane="0" via=":I9_1_0" tl="I9" linkIndex="1" dir="l" state="o"/>
    <connection from="J9J8" to="J8I8" fromLane="0" toLane="0" via=":J8_0_0" tl="J8" linkIndex="0" dir="r" state="O"/>
    <connection from="J9J8" to="J8J7" fromLane="0" toLane="0" via=":J8_1_0" tl="J8" linkIndex="1" dir="s" state="O"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_2" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_4" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_1" to="A3B3" fromLane="0" toLane="0" via=":A3_6_0" dir="l" state="m"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_2" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_3" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_4" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_5" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_1" to="A4B4" fromLane="0" toLane="0" via=":A4_6_0" dir="l" state="m"/>
    <connection from=":A4_6" to="A4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_2" to="A4A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_3" to="A4A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_4" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_5" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_1" to="A5B5" fromLane="0" toLane="0" via=":A5_6_0" dir="l" state="m"/>
    <connection from=":A5_6" to="A5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A5_2" to="A5A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_3" to="A5A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A5_4" to="A5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_5" to="A5A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_1" to="A6B6" fromLane="0" toLane="0" via=":A6_6_0" dir="l" state="m"/>
    <connection from=":A6_6" to="A6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A6_2" to="A6A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_3" to="A6A5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A6_4" to="A6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_5" to="A6A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A7_1" to="A7B7" fromLane="0" toLane="0" via=":A7_6_0" dir="l" state="m"/>
    <connection from=":A7_6" to="A7B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A7_2" to="A7A8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_3" to="A7A6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A7_4" to="A7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_5" to="A7A8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A8_0" to="A8A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A8_1" to="A8B8" fromLane="0" toLane="0" via=":A8_6_0" dir="l" state="m"/>
    <connection from=":A8_6" to="A8B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A8_2" to="A8A9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A8_3" to="A8A7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A8_4" to="A8B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A8_5" to="A8A9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A9_0" to="A9A8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A9_1" to="A9B9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="0" via=":B0_6_0" dir="l" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="0" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="0" via=":B1_14_0" dir="l" state="m"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="0" via=":B2_14_0" dir="l" state="m"/>
    <connection from=":B2_14" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="0" via=":B3_12_0" dir="l" state="m"/>
    <connection from=":B3_12" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_8" to="B3A3" fromLane="0" toLane="0" via=":B3_14_0" dir="l" state="m"/>
    <connection from=":B3_14" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_2" to="B4C4" fromLane="0" toLane="0" via=":B4_12_0" dir="l" state="m"/>
    <connection from=":B4_12" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" via=":B4_13_0" dir="l" state="m"/>
    <connection from=":B4_13" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_6" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_7" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_8" to="B4A4" fromLane="0" toLane="0" via=":B4_14_0" dir="l" state="m"/>
    <connection from=":B4_14" to="B4A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4B5" fromLane="0" toLane="0" via=":B4_15_0" dir="l" state="m"/>
    <connection from=":B4_15" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_0" to="B5A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_2" to="B5C5" fromLane="0" toLane="0" via=":B5_12_0" dir="l" state="m"/>
    <connection from=":B5_12" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_4" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="0" via=":B5_13_0" dir="l" state="m"/>
    <connection from=":B5_13" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_8" to="B5A5" fromLane="0" toLane="0" via=":B5_14_0" dir="l" state="m"/>
    <connection from=":B5_14" to="B5A5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_9" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_10" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_11" to="B5B6" fromLane="0" toLane="0" via=":B5_15_0" dir="l" state="m"/>
    <connection from=":B5_15" to="B5B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_0" to="B6A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_2" to="B6C6" fromLane="0" toLane="0" via=":B6_12_0" dir="l" state="m"/>
    <connection from=":B6_12" to="B6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_3" to="B6B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_4" to="B6A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_5" to="B6B5" fromLane="0" toLane="0" via=":B6_13_0" dir="l" state="m"/>
    <connection from=":B6_13" to="B6B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_6" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_7" to="B6B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_8" to="B6A6" fromLane="0" toLane="0" via=":B6_14_0" dir="l" state="m"/>
    <connection from=":B6_14" to="B6A6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_9" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_10" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_11" to="B6B7" fromLane="0" toLane="0" via=":B6_15_0" dir="l" state="m"/>
    <connection from=":B6_15" to="B6B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_1" to="B7B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_2" to="B7C7" fromLane="0" toLane="0" via=":B7_12_0" dir="l" state="m"/>
    <connection from=":B7_12" to="B7C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_3" to="B7B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_4" to="B7A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_5" to="B7B6" fromLane="0" toLane="0" via=":B7_13_0" dir="l" state="m"/>
    <connection from=":B7_13" to="B7B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_6" to="B7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_7" to="B7B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_8" to="B7A7" fromLane="0" toLane="0" via=":B7_14_0" dir="l" state="m"/>
    <connection from=":B7_14" to="B7A7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B7_9" to="B7B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_10" to="B7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_11" to="B7B8" fromLane="0" toLane="0" via=":B7_15_0" dir="l" state="m"/>
    <connection from=":B7_15" to="B7B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_0" to="B8A8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_1" to="B8B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_2" to="B8C8" fromLane="0" toLane="0" via=":B8_12_0" dir="l" state="m"/>
    <connection from=":B8_12" to="B8C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_3" to="B8B9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_4" to="B8A8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_5" to="B8B7" fromLane="0" toLane="0" via=":B8_13_0" dir="l" state="m"/>
    <connection from=":B8_13" to="B8B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_6" to="B8C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_7" to="B8B9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_8" to="B8A8" fromLane="0" toLane="0" via=":B8_14_0" dir="l" state="m"/>
    <connection from=":B8_14" to="B8A8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B8_9" to="B8B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B8_10" to="B8C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B8_11" to="B8B9" fromLane="0" toLane="0" via=":B8_15_0" dir="l" state="m"/>
    <connection from=":B8_15" to="B8B9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B9_0" to="B9A9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B9_1" to="B9B8" fromLane="0" toLane="0" via=":B9_6_0" dir="l" state="m"/>
    <connection from=":B9_6" to="B9B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B9_2" to="B9C9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B9_3" to="B9A9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B9_4" to="B9B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B9_5" to="B9C9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="0" via=":C0_6_0" dir="l" state="m"/>
    <connection from=":C0_6" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="0" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="0" via=":C1_14_0" dir="l" state="m"/>
    <connection from=":C1_14" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="0" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="0" via=":C2_14_0" dir="l" state="m"/>
    <connection from=":C2_14" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="0" via=":C3_12_0" dir="l" state="m"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="0" via=":C3_13_0" dir="l" state="m"/>
    <connection from=":C3_13" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_6" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="0" via=":C3_14_0" dir="l" state="m"/>
    <connection from=":C3_14" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_2" to="C4D4" fromLane="0" toLane="0" via=":C4_12_0" dir="l" state="m"/>
    <connection from=":C4_12" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4C3" fromLane="0" toLane="0" via=":C4_13_0" dir="l" state="m"/>
    <connection from=":C4_13" to="C4C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_6" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_7" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="0" via=":C4_14_0" dir="l" state="m"/>
    <connection from=":C4_14" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4C5" fromLane="0" toLane="0" via=":C4_15_0" dir="l" state="m"/>
    <connection from=":C4_15" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_2" to="C5D5" fromLane="0" toLane="0" via=":C5_12_0" dir="l" state="m"/>
    <connection from=":C5_12" to="C5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_3" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="0" toLane="0" via=":C5_13_0" dir="l" state="m"/>
    <connection from=":C5_13" to="C5C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_6" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_7" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_8" to="C5B5" fromLane="0" toLane="0" via=":C5_14_0" dir="l" state="m"/>
    <connection from=":C5_14" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_9" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_10" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_11" to="C5C6" fromLane="0" toLane="0" via=":C5_15_0" dir="l" state="m"/>
    <connection from=":C5_15" to="C5C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_2" to="C6D6" fromLane="0" toLane="0" via=":C6_12_0" dir="l" state="m"/>
    <connection from=":C6_12" to="C6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_3" to="C6C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_4" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_5" to="C6C5" fromLane="0" toLane="0" via=":C6_13_0" dir="l" state="m"/>
    <connection from=":C6_13" to="C6C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_6" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_7" to="C6C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_8" to="C6B6" fromLane="0" toLane="0" via=":C6_14_0" dir="l" state="m"/>
    <connection from=":C6_14" to="C6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_9" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_10" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_11" to="C6C7" fromLane="0" toLane="0" via=":C6_15_0" dir="l" state="m"/>
    <connection from=":C6_15" to="C6C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_1" to="C7C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_2" to="C7D7" fromLane="0" toLane="0" via=":C7_12_0" dir="l" state="m"/>
    <connection from=":C7_12" to="C7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_3" to="C7C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_4" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_5" to="C7C6" fromLane="0" toLane="0" via=":C7_13_0" dir="l" state="m"/>
    <connection from=":C7_13" to="C7C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_6" to="C7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_7" to="C7C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_8" to="C7B7" fromLane="0" toLane="0" via=":C7_14_0" dir="l" state="m"/>
    <connection from=":C7_14" to="C7B7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C7_9" to="C7C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_10" to="C7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_11" to="C7C8" fromLane="0" toLane="0" via=":C7_15_0" dir="l" state="m"/>
    <connection from=":C7_15" to="C7C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_0" to="C8B8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_1" to="C8C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_2" to="C8D8" fromLane="0" toLane="0" via=":C8_12_0" dir="l" state="m"/>
    <connection from=":C8_12" to="C8D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_3" to="C8C9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_4" to="C8B8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_5" to="C8C7" fromLane="0" toLane="0" via=":C8_13_0" dir="l" state="m"/>
    <connection from=":C8_13" to="C8C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_6" to="C8D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_7" to="C8C9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_8" to="C8B8" fromLane="0" toLane="0" via=":C8_14_0" dir="l" state="m"/>
    <connection from=":C8_14" to="C8B8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C8_9" to="C8C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C8_10" to="C8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C8_11" to="C8C9" fromLane="0" toLane="0" via=":C8_15_0" dir="l" state="m"/>
    <connection from=":C8_15" to="C8C9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C9_0" to="C9B9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C9_1" to="C9C8" fromLane="0" toLane="0" via=":C9_6_0" dir="l" state="m"/>
    <connection from=":C9_6" to="C9C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C9_2" to="C9D9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C9_3" to="C9B9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C9_4" to="C9C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C9_5" to="C9D9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_3" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_4" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0D1" fromLane="0" toLane="0" via=":D0_6_0" dir="l" state="m"/>
    <connection from=":D0_6" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="0" via=":D1_12_0" dir="l" state="m"/>
    <connection from=":D1_12" to="D1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D0" fromLane="0" toLane="0" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_6" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="0" via=":D1_14_0" dir="l" state="m"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2E2" fromLane="0" toLane="0" via=":D2_12_0" dir="l" state="m"/>
    <connection from=":D2_12" to="D2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="0" via=":D2_13_0" dir="l" state="m"/>
    <connection from=":D2_13" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_6" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="0" via=":D2_14_0" dir="l" state="m"/>
    <connection from=":D2_14" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_9" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" via=":D2_15_0" dir="l" state="m"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3E3" fromLane="0" toLane="0" via=":D3_12_0" dir="l" state="m"/>
    <connection from=":D3_12" to="D3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="0" via=":D3_13_0" dir="l" state="m"/>
    <connection from=":D3_13" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_6" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_8" to="D3C3" fromLane="0" toLane="0" via=":D3_14_0" dir="l" state="m"/>
    <connection from=":D3_14" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_9" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_10" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="0" via=":D3_15_0" dir="l" state="m"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_2" to="D4E4" fromLane="0" toLane="0" via=":D4_12_0" dir="l" state="m"/>
    <connection from=":D4_12" to="D4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_3" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4D3" fromLane="0" toLane="0" via=":D4_13_0" dir="l" state="m"/>
    <connection from=":D4_13" to="D4D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_6" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_7" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="0" via=":D4_14_0" dir="l" state="m"/>
    <connection from=":D4_14" to="D4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_9" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_10" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_11" to="D4D5" fromLane="0" toLane="0" via=":D4_15_0" dir="l" state="m"/>
    <connection from=":D4_15" to="D4D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_2" to="D5E5" fromLane="0" toLane="0" via=":D5_12_0" dir="l" state="m"/>
    <connection from=":D5_12" to="D5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_3" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_4" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_5" to="D5D4" fromLane="0" toLane="0" via=":D5_13_0" dir="l" state="m"/>
    <connection from=":D5_13" to="D5D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_6" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_7" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_8" to="D5C5" fromLane="0" toLane="0" via=":D5_14_0" dir="l" state="m"/>
    <connection from=":D5_14" to="D5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_9" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_10" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_11" to="D5D6" fromLane="0" toLane="0" via=":D5_15_0" dir="l" state="m"/>
    <connection from=":D5_15" to="D5D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_2" to="D6E6" fromLane="0" toLane="0" via=":D6_12_0" dir="l" state="m"/>
    <connection from=":D6_12" to="D6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_3" to="D6D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_4" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_5" to="D6D5" fromLane="0" toLane="0" via=":D6_13_0" dir="l" state="m"/>
    <connection from=":D6_13" to="D6D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_6" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_7" to="D6D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_8" to="D6C6" fromLane="0" toLane="0" via=":D6_14_0" dir="l" state="m"/>
    <connection from=":D6_14" to="D6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_9" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_10" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_11" to="D6D7" fromLane="0" toLane="0" via=":D6_15_0" dir="l" state="m"/>
    <connection from=":D6_15" to="D6D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_1" to="D7D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_2" to="D7E7" fromLane="0" toLane="0" via=":D7_12_0" dir="l" state="m"/>
    <connection from=":D7_12" to="D7E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_3" to="D7D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_4" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_5" to="D7D6" fromLane="0" toLane="0" via=":D7_13_0" dir="l" state="m"/>
    <connection from=":D7_13" to="D7D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_6" to="D7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_7" to="D7D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_8" to="D7C7" fromLane="0" toLane="0" via=":D7_14_0" dir="l" state="m"/>
    <connection from=":D7_14" to="D7C7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D7_9" to="D7D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_10" to="D7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_11" to="D7D8" fromLane="0" toLane="0" via=":D7_15_0" dir="l" state="m"/>
    <connection from=":D7_15" to="D7D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_0" to="D8C8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_1" to="D8D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_2" to="D8E8" fromLane="0" toLane="0" via=":D8_12_0" dir="l" state="m"/>
    <connection from=":D8_12" to="D8E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_3" to="D8D9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_4" to="D8C8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_5" to="D8D7" fromLane="0" toLane="0" via=":D8_13_0" dir="l" state="m"/>
    <connection from=":D8_13" to="D8D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_6" to="D8E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_7" to="D8D9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_8" to="D8C8" fromLane="0" toLane="0" via=":D8_14_0" dir="l" state="m"/>
    <connection from=":D8_14" to="D8C8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D8_9" to="D8D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D8_10" to="D8E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D8_11" to="D8D9" fromLane="0" toLane="0" via=":D8_15_0" dir="l" state="m"/>
    <connection from=":D8_15" to="D8D9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D9_0" to="D9C9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D9_1" to="D9D8" fromLane="0" toLane="0" via=":D9_6_0" dir="l" state="m"/>
    <connection from=":D9_6" to="D9D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D9_2" to="D9E9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D9_3" to="D9C9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D9_4" to="D9D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D9_5" to="D9E9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0F0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_3" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_4" to="E0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0E1" fromLane="0" toLane="0" via=":E0_6_0" dir="l" state="m"/>
    <connection from=":E0_6" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_2" to="E1F1" fromLane="0" toLane="0" via=":E1_12_0" dir="l" state="m"/>
    <connection from=":E1_12" to="E1F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_3" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_4" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1E0" fromLane="0" toLane="0" via=":E1_13_0" dir="l" state="m"/>
    <connection from=":E1_13" to="E1E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_6" to="E1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_7" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_8" to="E1D1" fromLane="0" toLane="0" via=":E1_14_0" dir="l" state="m"/>
    <connection from=":E1_14" to="E1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_9" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_10" to="E1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="0" toLane="0" via=":E1_15_0" dir="l" state="m"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_2" to="E2F2" fromLane="0" toLane="0" via=":E2_12_0" dir="l" state="m"/>
    <connection from=":E2_12" to="E2F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_3" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_4" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2E1" fromLane="0" toLane="0" via=":E2_13_0" dir="l" state="m"/>
    <connection from=":E2_13" to="E2E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_6" to="E2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_7" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_8" to="E2D2" fromLane="0" toLane="0" via=":E2_14_0" dir="l" state="m"/>
    <connection from=":E2_14" to="E2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_9" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_10" to="E2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="0" toLane="0" via=":E2_15_0" dir="l" state="m"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_2" to="E3F3" fromLane="0" toLane="0" via=":E3_12_0" dir="l" state="m"/>
    <connection from=":E3_12" to="E3F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_4" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_5" to="E3E2" fromLane="0" toLane="0" via=":E3_13_0" dir="l" state="m"/>
    <connection from=":E3_13" to="E3E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_6" to="E3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_7" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_8" to="E3D3" fromLane="0" toLane="0" via=":E3_14_0" dir="l" state="m"/>
    <connection from=":E3_14" to="E3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_9" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_10" to="E3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="0" toLane="0" via=":E3_15_0" dir="l" state="m"/>
    <connection from=":E3_15" to="E3E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_2" to="E4F4" fromLane="0" toLane="0" via=":E4_12_0" dir="l" state="m"/>
    <connection from=":E4_12" to="E4F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_3" to="E4E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_4" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4E3" fromLane="0" toLane="0" via=":E4_13_0" dir="l" state="m"/>
    <connection from=":E4_13" to="E4E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_6" to="E4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_7" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_8" to="E4D4" fromLane="0" toLane="0" via=":E4_14_0" dir="l" state="m"/>
    <connection from=":E4_14" to="E4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_9" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_10" to="E4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_11" to="E4E5" fromLane="0" toLane="0" via=":E4_15_0" dir="l" state="m"/>
    <connection from=":E4_15" to="E4E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_0" to="E5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_2" to="E5F5" fromLane="0" toLane="0" via=":E5_12_0" dir="l" state="m"/>
    <connection from=":E5_12" to="E5F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_3" to="E5E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_4" to="E5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_5" to="E5E4" fromLane="0" toLane="0" via=":E5_13_0" dir="l" state="m"/>
    <connection from=":E5_13" to="E5E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_6" to="E5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_7" to="E5E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_8" to="E5D5" fromLane="0" toLane="0" via=":E5_14_0" dir="l" state="m"/>
    <connection from=":E5_14" to="E5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_9" to="E5E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_10" to="E5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_11" to="E5E6" fromLane="0" toLane="0" via=":E5_15_0" dir="l" state="m"/>
    <connection from=":E5_15" to="E5E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_0" to="E6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_2" to="E6F6" fromLane="0" toLane="0" via=":E6_12_0" dir="l" state="m"/>
    <connection from=":E6_12" to="E6F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_3" to="E6E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_4" to="E6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_5" to="E6E5" fromLane="0" toLane="0" via=":E6_13_0" dir="l" state="m"/>
    <connection from=":E6_13" to="E6E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_6" to="E6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_7" to="E6E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_8" to="E6D6" fromLane="0" toLane="0" via=":E6_14_0" dir="l" state="m"/>
    <connection from=":E6_14" to="E6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_9" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_10" to="E6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_11" to="E6E7" fromLane="0" toLane="0" via=":E6_15_0" dir="l" state="m"/>
    <connection from=":E6_15" to="E6E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_0" to="E7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_1" to="E7E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_2" to="E7F7" fromLane="0" toLane="0" via=":E7_12_0" dir="l" state="m"/>
    <connection from=":E7_12" to="E7F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_3" to="E7E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_4" to="E7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_5" to="E7E6" fromLane="0" toLane="0" via=":E7_13_0" dir="l" state="m"/>
    <connection from=":E7_13" to="E7E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_6" to="E7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_7" to="E7E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_8" to="E7D7" fromLane="0" toLane="0" via=":E7_14_0" dir="l" state="m"/>
    <connection from=":E7_14" to="E7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_9" to="E7E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_10" to="E7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E7_11" to="E7E8" fromLane="0" toLane="0" via=":E7_15_0" dir="l" state="m"/>
    <connection from=":E7_15" to="E7E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_0" to="E8D8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_1" to="E8E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_2" to="E8F8" fromLane="0" toLane="0" via=":E8_12_0" dir="l" state="m"/>
    <connection from=":E8_12" to="E8F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_3" to="E8E9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_4" to="E8D8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_5" to="E8E7" fromLane="0" toLane="0" via=":E8_13_0" dir="l" state="m"/>
    <connection from=":E8_13" to="E8E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_6" to="E8F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_7" to="E8E9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_8" to="E8D8" fromLane="0" toLane="0" via=":E8_14_0" dir="l" state="m"/>
    <connection from=":E8_14" to="E8D8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E8_9" to="E8E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E8_10" to="E8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E8_11" to="E8E9" fromLane="0" toLane="0" via=":E8_15_0" dir="l" state="m"/>
    <connection from=":E8_15" to="E8E9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E9_0" to="E9D9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E9_1" to="E9E8" fromLane="0" toLane="0" via=":E9_6_0" dir="l" state="m"/>
    <connection from=":E9_6" to="E9E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E9_2" to="E9F9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E9_3" to="E9D9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E9_4" to="E9E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E9_5" to="E9F9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_0" to="F0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_1" to="F0G0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F0_2" to="F0F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F0_3" to="F0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_4" to="F0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F0_5" to="F0F1" fromLane="0" toLane="0" via=":F0_6_0" dir="l" state="m"/>
    <connection from=":F0_6" to="F0F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_0" to="F1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_1" to="F1F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_2" to="F1G1" fromLane="0" toLane="0" via=":F1_12_0" dir="l" state="m"/>
    <connection from=":F1_12" to="F1G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_3" to="F1F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_4" to="F1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_5" to="F1F0" fromLane="0" toLane="0" via=":F1_13_0" dir="l" state="m"/>
    <connection from=":F1_13" to="F1F0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_6" to="F1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_7" to="F1F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_8" to="F1E1" fromLane="0" toLane="0" via=":F1_14_0" dir="l" state="m"/>
    <connection from=":F1_14" to="F1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F1_9" to="F1F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F1_10" to="F1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F1_11" to="F1F2" fromLane="0" toLane="0" via=":F1_15_0" dir="l" state="m"/>
    <connection from=":F1_15" to="F1F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_0" to="F2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_1" to="F2F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_2" to="F2G2" fromLane="0" toLane="0" via=":F2_12_0" dir="l" state="m"/>
    <connection from=":F2_12" to="F2G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_3" to="F2F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_4" to="F2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_5" to="F2F1" fromLane="0" toLane="0" via=":F2_13_0" dir="l" state="m"/>
    <connection from=":F2_13" to="F2F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_6" to="F2G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_7" to="F2F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_8" to="F2E2" fromLane="0" toLane="0" via=":F2_14_0" dir="l" state="m"/>
    <connection from=":F2_14" to="F2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F2_9" to="F2F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F2_10" to="F2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F2_11" to="F2F3" fromLane="0" toLane="0" via=":F2_15_0" dir="l" state="m"/>
    <connection from=":F2_15" to="F2F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_0" to="F3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_1" to="F3F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_2" to="F3G3" fromLane="0" toLane="0" via=":F3_12_0" dir="l" state="m"/>
    <connection from=":F3_12" to="F3G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_3" to="F3F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_4" to="F3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_5" to="F3F2" fromLane="0" toLane="0" via=":F3_13_0" dir="l" state="m"/>
    <connection from=":F3_13" to="F3F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_6" to="F3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_7" to="F3F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_8" to="F3E3" fromLane="0" toLane="0" via=":F3_14_0" dir="l" state="m"/>
    <connection from=":F3_14" to="F3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F3_9" to="F3F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F3_10" to="F3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F3_11" to="F3F4" fromLane="0" toLane="0" via=":F3_15_0" dir="l" state="m"/>
    <connection from=":F3_15" to="F3F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_0" to="F4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_1" to="F4F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_2" to="F4G4" fromLane="0" toLane="0" via=":F4_12_0" dir="l" state="m"/>
    <connection from=":F4_12" to="F4G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_3" to="F4F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_4" to="F4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_5" to="F4F3" fromLane="0" toLane="0" via=":F4_13_0" dir="l" state="m"/>
    <connection from=":F4_13" to="F4F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_6" to="F4G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_7" to="F4F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_8" to="F4E4" fromLane="0" toLane="0" via=":F4_14_0" dir="l" state="m"/>
    <connection from=":F4_14" to="F4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F4_9" to="F4F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F4_10" to="F4G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F4_11" to="F4F5" fromLane="0" toLane="0" via=":F4_15_0" dir="l" state="m"/>
    <connection from=":F4_15" to="F4F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_0" to="F5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_1" to="F5F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_2" to="F5G5" fromLane="0" toLane="0" via=":F5_12_0" dir="l" state="m"/>
    <connection from=":F5_12" to="F5G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_3" to="F5F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_4" to="F5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_5" to="F5F4" fromLane="0" toLane="0" via=":F5_13_0" dir="l" state="m"/>
    <connection from=":F5_13" to="F5F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_6" to="F5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_7" to="F5F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_8" to="F5E5" fromLane="0" toLane="0" via=":F5_14_0" dir="l" state="m"/>
    <connection from=":F5_14" to="F5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F5_9" to="F5F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F5_10" to="F5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F5_11" to="F5F6" fromLane="0" toLane="0" via=":F5_15_0" dir="l" state="m"/>
    <connection from=":F5_15" to="F5F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_0" to="F6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_1" to="F6F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_2" to="F6G6" fromLane="0" toLane="0" via=":F6_12_0" dir="l" state="m"/>
    <connection from=":F6_12" to="F6G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_3" to="F6F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_4" to="F6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_5" to="F6F5" fromLane="0" toLane="0" via=":F6_13_0" dir="l" state="m"/>
    <connection from=":F6_13" to="F6F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_6" to="F6G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_7" to="F6F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_8" to="F6E6" fromLane="0" toLane="0" via=":F6_14_0" dir="l" state="m"/>
    <connection from=":F6_14" to="F6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F6_9" to="F6F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F6_10" to="F6G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F6_11" to="F6F7" fromLane="0" toLane="0" via=":F6_15_0" dir="l" state="m"/>
    <connection from=":F6_15" to="F6F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_0" to="F7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_1" to="F7F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_2" to="F7G7" fromLane="0" toLane="0" via=":F7_12_0" dir="l" state="m"/>
    <connection from=":F7_12" to="F7G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_3" to="F7F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_4" to="F7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_5" to="F7F6" fromLane="0" toLane="0" via=":F7_13_0" dir="l" state="m"/>
    <connection from=":F7_13" to="F7F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_6" to="F7G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_7" to="F7F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_8" to="F7E7" fromLane="0" toLane="0" via=":F7_14_0" dir="l" state="m"/>
    <connection from=":F7_14" to="F7E7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F7_9" to="F7F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F7_10" to="F7G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F7_11" to="F7F8" fromLane="0" toLane="0" via=":F7_15_0" dir="l" state="m"/>
    <connection from=":F7_15" to="F7F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_0" to="F8E8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_1" to="F8F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_2" to="F8G8" fromLane="0" toLane="0" via=":F8_12_0" dir="l" state="m"/>
    <connection from=":F8_12" to="F8G8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_3" to="F8F9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_4" to="F8E8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_5" to="F8F7" fromLane="0" toLane="0" via=":F8_13_0" dir="l" state="m"/>
    <connection from=":F8_13" to="F8F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_6" to="F8G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_7" to="F8F9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_8" to="F8E8" fromLane="0" toLane="0" via=":F8_14_0" dir="l" state="m"/>
    <connection from=":F8_14" to="F8E8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F8_9" to="F8F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F8_10" to="F8G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F8_11" to="F8F9" fromLane="0" toLane="0" via=":F8_15_0" dir="l" state="m"/>
    <connection from=":F8_15" to="F8F9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F9_0" to="F9E9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F9_1" to="F9F8" fromLane="0" toLane="0" via=":F9_6_0" dir="l" state="m"/>
    <connection from=":F9_6" to="F9F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F9_2" to="F9G9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F9_3" to="F9E9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":F9_4" to="F9F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":F9_5" to="F9G9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_0" to="G0F0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_1" to="G0H0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G0_2" to="G0G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G0_3" to="G0F0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_4" to="G0H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G0_5" to="G0G1" fromLane="0" toLane="0" via=":G0_6_0" dir="l" state="m"/>
    <connection from=":G0_6" to="G0G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_0" to="G1F1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_1" to="G1G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_2" to="G1H1" fromLane="0" toLane="0" via=":G1_12_0" dir="l" state="m"/>
    <connection from=":G1_12" to="G1H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_3" to="G1G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_4" to="G1F1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_5" to="G1G0" fromLane="0" toLane="0" via=":G1_13_0" dir="l" state="m"/>
    <connection from=":G1_13" to="G1G0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_6" to="G1H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_7" to="G1G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_8" to="G1F1" fromLane="0" toLane="0" via=":G1_14_0" dir="l" state="m"/>
    <connection from=":G1_14" to="G1F1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G1_9" to="G1G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G1_10" to="G1H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_11" to="G1G2" fromLane="0" toLane="0" via=":G1_15_0" dir="l" state="m"/>
    <connection from=":G1_15" to="G1G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_0" to="G2F2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_1" to="G2G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_2" to="G2H2" fromLane="0" toLane="0" via=":G2_12_0" dir="l" state="m"/>
    <connection from=":G2_12" to="G2H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_3" to="G2G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_4" to="G2F2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_5" to="G2G1" fromLane="0" toLane="0" via=":G2_13_0" dir="l" state="m"/>
    <connection from=":G2_13" to="G2G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_6" to="G2H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_7" to="G2G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_8" to="G2F2" fromLane="0" toLane="0" via=":G2_14_0" dir="l" state="m"/>
    <connection from=":G2_14" to="G2F2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G2_9" to="G2G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G2_10" to="G2H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_11" to="G2G3" fromLane="0" toLane="0" via=":G2_15_0" dir="l" state="m"/>
    <connection from=":G2_15" to="G2G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_0" to="G3F3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_1" to="G3G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_2" to="G3H3" fromLane="0" toLane="0" via=":G3_12_0" dir="l" state="m"/>
    <connection from=":G3_12" to="G3H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_3" to="G3G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_4" to="G3F3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_5" to="G3G2" fromLane="0" toLane="0" via=":G3_13_0" dir="l" state="m"/>
    <connection from=":G3_13" to="G3G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_6" to="G3H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_7" to="G3G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_8" to="G3F3" fromLane="0" toLane="0" via=":G3_14_0" dir="l" state="m"/>
    <connection from=":G3_14" to="G3F3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G3_9" to="G3G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G3_10" to="G3H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_11" to="G3G4" fromLane="0" toLane="0" via=":G3_15_0" dir="l" state="m"/>
    <connection from=":G3_15" to="G3G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_0" to="G4F4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_1" to="G4G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_2" to="G4H4" fromLane="0" toLane="0" via=":G4_12_0" dir="l" state="m"/>
    <connection from=":G4_12" to="G4H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_3" to="G4G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_4" to="G4F4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_5" to="G4G3" fromLane="0" toLane="0" via=":G4_13_0" dir="l" state="m"/>
    <connection from=":G4_13" to="G4G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_6" to="G4H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_7" to="G4G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_8" to="G4F4" fromLane="0" toLane="0" via=":G4_14_0" dir="l" state="m"/>
    <connection from=":G4_14" to="G4F4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G4_9" to="G4G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G4_10" to="G4H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_11" to="G4G5" fromLane="0" toLane="0" via=":G4_15_0" dir="l" state="m"/>
    <connection from=":G4_15" to="G4G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_0" to="G5F5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_1" to="G5G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_2" to="G5H5" fromLane="0" toLane="0" via=":G5_12_0" dir="l" state="m"/>
    <connection from=":G5_12" to="G5H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_3" to="G5G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_4" to="G5F5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_5" to="G5G4" fromLane="0" toLane="0" via=":G5_13_0" dir="l" state="m"/>
    <connection from=":G5_13" to="G5G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_6" to="G5H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_7" to="G5G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_8" to="G5F5" fromLane="0" toLane="0" via=":G5_14_0" dir="l" state="m"/>
    <connection from=":G5_14" to="G5F5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G5_9" to="G5G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G5_10" to="G5H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_11" to="G5G6" fromLane="0" toLane="0" via=":G5_15_0" dir="l" state="m"/>
    <connection from=":G5_15" to="G5G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_0" to="G6F6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_1" to="G6G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_2" to="G6H6" fromLane="0" toLane="0" via=":G6_12_0" dir="l" state="m"/>
    <connection from=":G6_12" to="G6H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_3" to="G6G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_4" to="G6F6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_5" to="G6G5" fromLane="0" toLane="0" via=":G6_13_0" dir="l" state="m"/>
    <connection from=":G6_13" to="G6G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_6" to="G6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_7" to="G6G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_8" to="G6F6" fromLane="0" toLane="0" via=":G6_14_0" dir="l" state="m"/>
    <connection from=":G6_14" to="G6F6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G6_9" to="G6G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G6_10" to="G6H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_11" to="G6G7" fromLane="0" toLane="0" via=":G6_15_0" dir="l" state="m"/>
    <connection from=":G6_15" to="G6G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_0" to="G7F7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_1" to="G7G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_2" to="G7H7" fromLane="0" toLane="0" via=":G7_12_0" dir="l" state="m"/>
    <connection from=":G7_12" to="G7H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_3" to="G7G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_4" to="G7F7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_5" to="G7G6" fromLane="0" toLane="0" via=":G7_13_0" dir="l" state="m"/>
    <connection from=":G7_13" to="G7G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_6" to="G7H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_7" to="G7G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_8" to="G7F7" fromLane="0" toLane="0" via=":G7_14_0" dir="l" state="m"/>
    <connection from=":G7_14" to="G7F7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G7_9" to="G7G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G7_10" to="G7H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G7_11" to="G7G8" fromLane="0" toLane="0" via=":G7_15_0" dir="l" state="m"/>
    <connection from=":G7_15" to="G7G8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_0" to="G8F8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_1" to="G8G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_2" to="G8H8" fromLane="0" toLane="0" via=":G8_12_0" dir="l" state="m"/>
    <connection from=":G8_12" to="G8H8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_3" to="G8G9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_4" to="G8F8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_5" to="G8G7" fromLane="0" toLane="0" via=":G8_13_0" dir="l" state="m"/>
    <connection from=":G8_13" to="G8G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_6" to="G8H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_7" to="G8G9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_8" to="G8F8" fromLane="0" toLane="0" via=":G8_14_0" dir="l" state="m"/>
    <connection from=":G8_14" to="G8F8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G8_9" to="G8G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G8_10" to="G8H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G8_11" to="G8G9" fromLane="0" toLane="0" via=":G8_15_0" dir="l" state="m"/>
    <connection from=":G8_15" to="G8G9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G9_0" to="G9F9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G9_1" to="G9G8" fromLane="0" toLane="0" via=":G9_6_0" dir="l" state="m"/>
    <connection from=":G9_6" to="G9G8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G9_2" to="G9H9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G9_3" to="G9F9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":G9_4" to="G9G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G9_5" to="G9H9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_0" to="H0G0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H0_1" to="H0I0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H0_2" to="H0H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H0_3" to="H0G0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_4" to="H0I0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H0_5" to="H0H1" fromLane="0" toLane="0" via=":H0_6_0" dir="l" state="m"/>
    <connection from=":H0_6" to="H0H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_0" to="H1G1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_1" to="H1H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_2" to="H1I1" fromLane="0" toLane="0" via=":H1_12_0" dir="l" state="m"/>
    <connection from=":H1_12" to="H1I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_3" to="H1H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_4" to="H1G1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_5" to="H1H0" fromLane="0" toLane="0" via=":H1_13_0" dir="l" state="m"/>
    <connection from=":H1_13" to="H1H0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_6" to="H1I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_7" to="H1H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_8" to="H1G1" fromLane="0" toLane="0" via=":H1_14_0" dir="l" state="m"/>
    <connection from=":H1_14" to="H1G1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H1_9" to="H1H0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H1_10" to="H1I1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H1_11" to="H1H2" fromLane="0" toLane="0" via=":H1_15_0" dir="l" state="m"/>
    <connection from=":H1_15" to="H1H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_0" to="H2G2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_1" to="H2H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_2" to="H2I2" fromLane="0" toLane="0" via=":H2_12_0" dir="l" state="m"/>
    <connection from=":H2_12" to="H2I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_3" to="H2H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_4" to="H2G2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_5" to="H2H1" fromLane="0" toLane="0" via=":H2_13_0" dir="l" state="m"/>
    <connection from=":H2_13" to="H2H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_6" to="H2I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_7" to="H2H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_8" to="H2G2" fromLane="0" toLane="0" via=":H2_14_0" dir="l" state="m"/>
    <connection from=":H2_14" to="H2G2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H2_9" to="H2H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H2_10" to="H2I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H2_11" to="H2H3" fromLane="0" toLane="0" via=":H2_15_0" dir="l" state="m"/>
    <connection from=":H2_15" to="H2H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_0" to="H3G3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_1" to="H3H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_2" to="H3I3" fromLane="0" toLane="0" via=":H3_12_0" dir="l" state="m"/>
    <connection from=":H3_12" to="H3I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_3" to="H3H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_4" to="H3G3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_5" to="H3H2" fromLane="0" toLane="0" via=":H3_13_0" dir="l" state="m"/>
    <connection from=":H3_13" to="H3H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_6" to="H3I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_7" to="H3H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_8" to="H3G3" fromLane="0" toLane="0" via=":H3_14_0" dir="l" state="m"/>
    <connection from=":H3_14" to="H3G3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H3_9" to="H3H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H3_10" to="H3I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H3_11" to="H3H4" fromLane="0" toLane="0" via=":H3_15_0" dir="l" state="m"/>
    <connection from=":H3_15" to="H3H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_0" to="H4G4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_1" to="H4H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_2" to="H4I4" fromLane="0" toLane="0" via=":H4_12_0" dir="l" state="m"/>
    <connection from=":H4_12" to="H4I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_3" to="H4H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_4" to="H4G4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_5" to="H4H3" fromLane="0" toLane="0" via=":H4_13_0" dir="l" state="m"/>
    <connection from=":H4_13" to="H4H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_6" to="H4I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_7" to="H4H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_8" to="H4G4" fromLane="0" toLane="0" via=":H4_14_0" dir="l" state="m"/>
    <connection from=":H4_14" to="H4G4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H4_9" to="H4H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H4_10" to="H4I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H4_11" to="H4H5" fromLane="0" toLane="0" via=":H4_15_0" dir="l" state="m"/>
    <connection from=":H4_15" to="H4H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_0" to="H5G5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_1" to="H5H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_2" to="H5I5" fromLane="0" toLane="0" via=":H5_12_0" dir="l" state="m"/>
    <connection from=":H5_12" to="H5I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_3" to="H5H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_4" to="H5G5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_5" to="H5H4" fromLane="0" toLane="0" via=":H5_13_0" dir="l" state="m"/>
    <connection from=":H5_13" to="H5H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_6" to="H5I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_7" to="H5H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_8" to="H5G5" fromLane="0" toLane="0" via=":H5_14_0" dir="l" state="m"/>
    <connection from=":H5_14" to="H5G5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H5_9" to="H5H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H5_10" to="H5I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H5_11" to="H5H6" fromLane="0" toLane="0" via=":H5_15_0" dir="l" state="m"/>
    <connection from=":H5_15" to="H5H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_0" to="H6G6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_1" to="H6H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_2" to="H6I6" fromLane="0" toLane="0" via=":H6_12_0" dir="l" state="m"/>
    <connection from=":H6_12" to="H6I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_3" to="H6H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_4" to="H6G6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_5" to="H6H5" fromLane="0" toLane="0" via=":H6_13_0" dir="l" state="m"/>
    <connection from=":H6_13" to="H6H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_6" to="H6I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_7" to="H6H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_8" to="H6G6" fromLane="0" toLane="0" via=":H6_14_0" dir="l" state="m"/>
    <connection from=":H6_14" to="H6G6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H6_9" to="H6H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H6_10" to="H6I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H6_11" to="H6H7" fromLane="0" toLane="0" via=":H6_15_0" dir="l" state="m"/>
    <connection from=":H6_15" to="H6H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_0" to="H7G7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_1" to="H7H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_2" to="H7I7" fromLane="0" toLane="0" via=":H7_12_0" dir="l" state="m"/>
    <connection from=":H7_12" to="H7I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_3" to="H7H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_4" to="H7G7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_5" to="H7H6" fromLane="0" toLane="0" via=":H7_13_0" dir="l" state="m"/>
    <connection from=":H7_13" to="H7H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_6" to="H7I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_7" to="H7H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_8" to="H7G7" fromLane="0" toLane="0" via=":H7_14_0" dir="l" state="m"/>
    <connection from=":H7_14" to="H7G7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H7_9" to="H7H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H7_10" to="H7I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H7_11" to="H7H8" fromLane="0" toLane="0" via=":H7_15_0" dir="l" state="m"/>
    <connection from=":H7_15" to="H7H8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_0" to="H8G8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_1" to="H8H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_2" to="H8I8" fromLane="0" toLane="0" via=":H8_12_0" dir="l" state="m"/>
    <connection from=":H8_12" to="H8I8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_3" to="H8H9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_4" to="H8G8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_5" to="H8H7" fromLane="0" toLane="0" via=":H8_13_0" dir="l" state="m"/>
    <connection from=":H8_13" to="H8H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_6" to="H8I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_7" to="H8H9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_8" to="H8G8" fromLane="0" toLane="0" via=":H8_14_0" dir="l" state="m"/>
    <connection from=":H8_14" to="H8G8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H8_9" to="H8H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H8_10" to="H8I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H8_11" to="H8H9" fromLane="0" toLane="0" via=":H8_15_0" dir="l" state="m"/>
    <connection from=":H8_15" to="H8H9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H9_0" to="H9G9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":H9_1" to="H9H8" fromLane="0" toLane="0" via=":H9_6_0" dir="l" state="m"/>
    <connection from=":H9_6" to="H9H8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H9_2" to="H9I9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H9_3" to="H9G9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":H9_4" to="H9H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":H9_5" to="H9I9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I0_0" to="I0H0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I0_1" to="I0J0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I0_2" to="I0I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I0_3" to="I0H0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I0_4" to="I0J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I0_5" to="I0I1" fromLane="0" toLane="0" via=":I0_6_0" dir="l" state="m"/>
    <connection from=":I0_6" to="I0I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_0" to="I1H1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_1" to="I1I0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_2" to="I1J1" fromLane="0" toLane="0" via=":I1_12_0" dir="l" state="m"/>
    <connection from=":I1_12" to="I1J1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_3" to="I1I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_4" to="I1H1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_5" to="I1I0" fromLane="0" toLane="0" via=":I1_13_0" dir="l" state="m"/>
    <connection from=":I1_13" to="I1I0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_6" to="I1J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_7" to="I1I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_8" to="I1H1" fromLane="0" toLane="0" via=":I1_14_0" dir="l" state="m"/>
    <connection from=":I1_14" to="I1H1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I1_9" to="I1I0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I1_10" to="I1J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I1_11" to="I1I2" fromLane="0" toLane="0" via=":I1_15_0" dir="l" state="m"/>
    <connection from=":I1_15" to="I1I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_0" to="I2H2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_1" to="I2I1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_2" to="I2J2" fromLane="0" toLane="0" via=":I2_12_0" dir="l" state="m"/>
    <connection from=":I2_12" to="I2J2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_3" to="I2I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_4" to="I2H2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_5" to="I2I1" fromLane="0" toLane="0" via=":I2_13_0" dir="l" state="m"/>
    <connection from=":I2_13" to="I2I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_6" to="I2J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_7" to="I2I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_8" to="I2H2" fromLane="0" toLane="0" via=":I2_14_0" dir="l" state="m"/>
    <connection from=":I2_14" to="I2H2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I2_9" to="I2I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I2_10" to="I2J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I2_11" to="I2I3" fromLane="0" toLane="0" via=":I2_15_0" dir="l" state="m"/>
    <connection from=":I2_15" to="I2I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_0" to="I3H3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_1" to="I3I2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_2" to="I3J3" fromLane="0" toLane="0" via=":I3_12_0" dir="l" state="m"/>
    <connection from=":I3_12" to="I3J3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_3" to="I3I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_4" to="I3H3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_5" to="I3I2" fromLane="0" toLane="0" via=":I3_13_0" dir="l" state="m"/>
    <connection from=":I3_13" to="I3I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_6" to="I3J3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_7" to="I3I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_8" to="I3H3" fromLane="0" toLane="0" via=":I3_14_0" dir="l" state="m"/>
    <connection from=":I3_14" to="I3H3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I3_9" to="I3I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I3_10" to="I3J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I3_11" to="I3I4" fromLane="0" toLane="0" via=":I3_15_0" dir="l" state="m"/>
    <connection from=":I3_15" to="I3I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_0" to="I4H4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_1" to="I4I3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_2" to="I4J4" fromLane="0" toLane="0" via=":I4_12_0" dir="l" state="m"/>
    <connection from=":I4_12" to="I4J4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_3" to="I4I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_4" to="I4H4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_5" to="I4I3" fromLane="0" toLane="0" via=":I4_13_0" dir="l" state="m"/>
    <connection from=":I4_13" to="I4I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_6" to="I4J4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_7" to="I4I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_8" to="I4H4" fromLane="0" toLane="0" via=":I4_14_0" dir="l" state="m"/>
    <connection from=":I4_14" to="I4H4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I4_9" to="I4I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I4_10" to="I4J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I4_11" to="I4I5" fromLane="0" toLane="0" via=":I4_15_0" dir="l" state="m"/>
    <connection from=":I4_15" to="I4I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_0" to="I5H5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_1" to="I5I4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_2" to="I5J5" fromLane="0" toLane="0" via=":I5_12_0" dir="l" state="m"/>
    <connection from=":I5_12" to="I5J5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_3" to="I5I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_4" to="I5H5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_5" to="I5I4" fromLane="0" toLane="0" via=":I5_13_0" dir="l" state="m"/>
    <connection from=":I5_13" to="I5I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_6" to="I5J5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_7" to="I5I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_8" to="I5H5" fromLane="0" toLane="0" via=":I5_14_0" dir="l" state="m"/>
    <connection from=":I5_14" to="I5H5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I5_9" to="I5I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I5_10" to="I5J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I5_11" to="I5I6" fromLane="0" toLane="0" via=":I5_15_0" dir="l" state="m"/>
    <connection from=":I5_15" to="I5I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_0" to="I6H6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_1" to="I6I5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_2" to="I6J6" fromLane="0" toLane="0" via=":I6_12_0" dir="l" state="m"/>
    <connection from=":I6_12" to="I6J6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_3" to="I6I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_4" to="I6H6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_5" to="I6I5" fromLane="0" toLane="0" via=":I6_13_0" dir="l" state="m"/>
    <connection from=":I6_13" to="I6I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_6" to="I6J6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_7" to="I6I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_8" to="I6H6" fromLane="0" toLane="0" via=":I6_14_0" dir="l" state="m"/>
    <connection from=":I6_14" to="I6H6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I6_9" to="I6I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I6_10" to="I6J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I6_11" to="I6I7" fromLane="0" toLane="0" via=":I6_15_0" dir="l" state="m"/>
    <connection from=":I6_15" to="I6I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_0" to="I7H7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_1" to="I7I6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_2" to="I7J7" fromLane="0" toLane="0" via=":I7_12_0" dir="l" state="m"/>
    <connection from=":I7_12" to="I7J7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_3" to="I7I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_4" to="I7H7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_5" to="I7I6" fromLane="0" toLane="0" via=":I7_13_0" dir="l" state="m"/>
    <connection from=":I7_13" to="I7I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_6" to="I7J7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_7" to="I7I8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_8" to="I7H7" fromLane="0" toLane="0" via=":I7_14_0" dir="l" state="m"/>
    <connection from=":I7_14" to="I7H7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I7_9" to="I7I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I7_10" to="I7J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I7_11" to="I7I8" fromLane="0" toLane="0" via=":I7_15_0" dir="l" state="m"/>
    <connection from=":I7_15" to="I7I8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I8_0" to="I8H8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I8_1" to="I8I7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_2" to="I8J8" fromLane="0" toLane="0" via=":I8_12_0" dir="l" state="m"/>
    <connection from=":I8_12" to="I8J8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I8_3" to="I8I9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I8_4" to="I8H8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_5" to="I8I7" fromLane="0" toLane="0" via=":I8_13_0" dir="l" state="m"/>
    <connection from=":I8_13" to="I8I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I8_6" to="I8J8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I8_7" to="I8I9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_8" to="I8H8" fromLane="0" toLane="0" via=":I8_14_0" dir="l" state="m"/>
    <connection from=":I8_14" to="I8H8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I8_9" to="I8I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I8_10" to="I8J8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I8_11" to="I8I9" fromLane="0" toLane="0" via=":I8_15_0" dir="l" state="m"/>
    <connection from=":I8_15" to="I8I9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I9_0" to="I9H9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I9_1" to="I9I8" fromLane="0" toLane="0" via=":I9_6_0" dir="l" state="m"/>
    <connection from=":I9_6" to="I9I8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I9_2" to="I9J9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I9_3" to="I9H9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":I9_4" to="I9I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":I9_5" to="I9J9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0" to="J0I0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J0_1" to="J0J1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J1_0" to="J1I1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_1" to="J1J0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2" to="J1J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3" to="J1I1" fromLane="0" toLane="0" via=":J1_6_0" dir="l" state="m"/>
    <connection from=":J1_6" to="J1I1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J1_4" to="J1J0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_5" to="J1J2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_0" to="J2I2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_1" to="J2J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2" to="J2J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3" to="J2I2" fromLane="0" toLane="0" via=":J2_6_0" dir="l" state="m"/>
    <connection from=":J2_6" to="J2I2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_4" to="J2J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_5" to="J2J3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J3_0" to="J3I3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_1" to="J3J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2" to="J3J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3" to="J3I3" fromLane="0" toLane="0" via=":J3_6_0" dir="l" state="m"/>
    <connection from=":J3_6" to="J3I3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J3_4" to="J3J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_5" to="J3J4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J4_0" to="J4I4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J4_1" to="J4J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2" to="J4J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3" to="J4I4" fromLane="0" toLane="0" via=":J4_6_0" dir="l" state="m"/>
    <connection from=":J4_6" to="J4I4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J4_4" to="J4J3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J4_5" to="J4J5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J5_0" to="J5I5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J5_1" to="J5J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2" to="J5J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3" to="J5I5" fromLane="0" toLane="0" via=":J5_6_0" dir="l" state="m"/>
    <connection from=":J5_6" to="J5I5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J5_4" to="J5J4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J5_5" to="J5J6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J6_0" to="J6I6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_1" to="J6J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_2" to="J6J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_3" to="J6I6" fromLane="0" toLane="0" via=":J6_6_0" dir="l" state="m"/>
    <connection from=":J6_6" to="J6I6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J6_4" to="J6J5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_5" to="J6J7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J7_0" to="J7I7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J7_1" to="J7J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_2" to="J7J8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_3" to="J7I7" fromLane="0" toLane="0" via=":J7_6_0" dir="l" state="m"/>
    <connection from=":J7_6" to="J7I7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J7_4" to="J7J6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J7_5" to="J7J8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J8_0" to="J8I8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J8_1" to="J8J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J8_2" to="J8J9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J8_3" to="J8I8" fromLane="0" toLane="0" via=":J8_6_0" dir="l" state="m"/>
    <connection from=":J8_6" to="J8I8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J8_4" to="J8J7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J8_5" to="J8J9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J9_0" to="J9I9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J9_1" to="J9J8" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
