<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <!-- vType metro as in metro_line_one_way (Rail model, Table I physics). -->
    <vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="22.22" accel="2.0" decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" resCoef_constant="4.50408" resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>
    <route id="A_C" edges="a00_A1 a01 a02 a03_A2 a04 a05 a06_A3 a07 a08 t00 t01_T1 t02 t03 t04_T2 t05 t06 t07_T3 t08 t09 t10_T4 t11 c00 c01 c02_C1 c03 c04 c05_C2 c06"/>
    <route id="A_D" edges="a00_A1 a01 a02 a03_A2 a04 a05 a06_A3 a07 a08 t00 t01_T1 t02 t03 t04_T2 t05 t06 t07_T3 t08 t09 t10_T4 t11 d00 d01 d02_D1 d03 d04 d05_D2 d06"/>
    <route id="B_C" edges="b00_B1 b01 b02 b03_B2 b04 b05 t00 t01_T1 t02 t03 t04_T2 t05 t06 t07_T3 t08 t09 t10_T4 t11 c00 c01 c02_C1 c03 c04 c05_C2 c06"/>
    <route id="B_D" edges="b00_B1 b01 b02 b03_B2 b04 b05 t00 t01_T1 t02 t03 t04_T2 t05 t06 t07_T3 t08 t09 t10_T4 t11 d00 d01 d02_D1 d03 d04 d05_D2 d06"/>
    <vehicle id="A00" type="metro" route="A_C" depart="0" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A01" type="metro" route="A_C" depart="0" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B00" type="metro" route="B_D" depart="140" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="A02" type="metro" route="A_D" depart="240" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="B01" type="metro" route="B_D" depart="380" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="A03" type="metro" route="A_C" depart="480" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B02" type="metro" route="B_C" depart="620" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B03" type="metro" route="B_C" depart="620" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A04" type="metro" route="A_D" depart="720" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="B04" type="metro" route="B_C" depart="860" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A05" type="metro" route="A_C" depart="960" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A06" type="metro" route="A_C" depart="960" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B05" type="metro" route="B_D" depart="1100" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="A07" type="metro" route="A_D" depart="1200" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="B06" type="metro" route="B_D" depart="1340" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="A08" type="metro" route="A_C" depart="1440" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B07" type="metro" route="B_C" depart="1580" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A09" type="metro" route="A_D" depart="1680" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="B08" type="metro" route="B_C" depart="1820" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A10" type="metro" route="A_C" depart="1920" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A11" type="metro" route="A_C" depart="1920" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B09" type="metro" route="B_D" depart="2060" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="A12" type="metro" route="A_D" depart="2160" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="B10" type="metro" route="B_D" depart="2300" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="A13" type="metro" route="A_C" depart="2400" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B11" type="metro" route="B_C" depart="2540" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B12" type="metro" route="B_C" depart="2540" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A14" type="metro" route="A_D" depart="2640" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="B13" type="metro" route="B_C" depart="2780" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A15" type="metro" route="A_C" depart="2880" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="A16" type="metro" route="A_C" depart="2880" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B14" type="metro" route="B_D" depart="3020" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="A17" type="metro" route="A_D" depart="3120" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="B15" type="metro" route="B_D" depart="3260" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="D1" duration="30"/>
        <stop busStop="D2" duration="40"/>
    </vehicle>
    <vehicle id="A18" type="metro" route="A_C" depart="3360" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="A1" duration="30"/>
        <stop busStop="A2" duration="25"/>
        <stop busStop="A3" duration="35"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
    <vehicle id="B16" type="metro" route="B_C" depart="3500" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="B1" duration="30"/>
        <stop busStop="B2" duration="28"/>
        <stop busStop="T1" duration="40"/>
        <stop busStop="T2" duration="32"/>
        <stop busStop="T3" duration="27"/>
        <stop busStop="T4" duration="38"/>
        <stop busStop="C1" duration="25"/>
        <stop busStop="C2" duration="33"/>
    </vehicle>
</routes>
