<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <!-- Rail model, custom train: mass 383 t, maxTraction = 2 N/kg * 383 t = 766 kN, maxPower 17100 kW
         (> 766 kN * 22.23 m/s = 17028 kW, so traction is force-limited up to line speed),
         Davis resistance R(v) = 4.50408 + 0.29726928 v + 0.006128 v^2 kN (v in m/s),
         massFactor 1: a = (traction - resistance) / mass. accel is ignored by the Rail model. -->
    <vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="22.22" accel="2.0" decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" resCoef_constant="4.50408" resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>
    <route id="line" edges="e00_S01 e01 e02 e03_S02 e04 e05 e06_S03 e07 e08_S04 e09 e10 e11 e12_S05 e13 e14 e15_S06 e16 e17 e18 e19 e20_S07 e21 e22_S08 e23 e24 e25_S09 e26 e27_S10 e28 e29 e30 e31_S11 e32 e33 e34 e35_S12 e36"/>
    <vehicle id="c00.0" type="metro" route="line" depart="0" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c00.1" type="metro" route="line" depart="0" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c00.2" type="metro" route="line" depart="0" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c01.0" type="metro" route="line" depart="300" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c01.1" type="metro" route="line" depart="300" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c01.2" type="metro" route="line" depart="300" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c02.0" type="metro" route="line" depart="600" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c02.1" type="metro" route="line" depart="600" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c02.2" type="metro" route="line" depart="600" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c03.0" type="metro" route="line" depart="900" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c03.1" type="metro" route="line" depart="900" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c03.2" type="metro" route="line" depart="900" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c04.0" type="metro" route="line" depart="1200" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c04.1" type="metro" route="line" depart="1200" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c04.2" type="metro" route="line" depart="1200" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c05.0" type="metro" route="line" depart="1500" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c05.1" type="metro" route="line" depart="1500" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c05.2" type="metro" route="line" depart="1500" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c06.0" type="metro" route="line" depart="1800" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c06.1" type="metro" route="line" depart="1800" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c06.2" type="metro" route="line" depart="1800" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c07.0" type="metro" route="line" depart="2100" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c07.1" type="metro" route="line" depart="2100" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c07.2" type="metro" route="line" depart="2100" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c08.0" type="metro" route="line" depart="2400" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c08.1" type="metro" route="line" depart="2400" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c08.2" type="metro" route="line" depart="2400" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c09.0" type="metro" route="line" depart="2700" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c09.1" type="metro" route="line" depart="2700" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c09.2" type="metro" route="line" depart="2700" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c10.0" type="metro" route="line" depart="3000" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c10.1" type="metro" route="line" depart="3000" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c10.2" type="metro" route="line" depart="3000" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c11.0" type="metro" route="line" depart="3300" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c11.1" type="metro" route="line" depart="3300" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c11.2" type="metro" route="line" depart="3300" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
</routes>
