<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="22.22" accel="2.0" decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" resCoef_constant="4.50408" resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/>
    <vehicle id="c00.0" type="metro" depart="0" departPos="430" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="2550"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="5250"/>
    </vehicle>
    <vehicle id="c00.1" type="metro" depart="0" departPos="320" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="2550"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="5250"/>
    </vehicle>
    <vehicle id="c00.2" type="metro" depart="0" departPos="210" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="2550"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="5250"/>
    </vehicle>
    <vehicle id="c01.0" type="metro" depart="300" departPos="430" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="2850"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="5550"/>
    </vehicle>
    <vehicle id="c01.1" type="metro" depart="300" departPos="320" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="2850"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="5550"/>
    </vehicle>
    <vehicle id="c01.2" type="metro" depart="300" departPos="210" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="2850"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="5550"/>
    </vehicle>
    <vehicle id="c02.0" type="metro" depart="600" departPos="430" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="3150"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="5850"/>
    </vehicle>
    <vehicle id="c02.1" type="metro" depart="600" departPos="320" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="3150"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="5850"/>
    </vehicle>
    <vehicle id="c02.2" type="metro" depart="600" departPos="210" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="3150"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="5850"/>
    </vehicle>
    <vehicle id="c03.0" type="metro" depart="900" departPos="430" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="3450"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="6150"/>
    </vehicle>
    <vehicle id="c03.1" type="metro" depart="900" departPos="320" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="3450"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="6150"/>
    </vehicle>
    <vehicle id="c03.2" type="metro" depart="900" departPos="210" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="3450"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="6150"/>
    </vehicle>
    <vehicle id="c04.0" type="metro" depart="1200" departPos="430" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="3750"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="6450"/>
    </vehicle>
    <vehicle id="c04.1" type="metro" depart="1200" departPos="320" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="3750"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="6450"/>
    </vehicle>
    <vehicle id="c04.2" type="metro" depart="1200" departPos="210" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="3750"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="6450"/>
    </vehicle>
    <vehicle id="c05.0" type="metro" depart="1500" departPos="430" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4050"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="6750"/>
    </vehicle>
    <vehicle id="c05.1" type="metro" depart="1500" departPos="320" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4050"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="6750"/>
    </vehicle>
    <vehicle id="c05.2" type="metro" depart="1500" departPos="210" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4050"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="6750"/>
    </vehicle>
    <vehicle id="c06.0" type="metro" depart="1800" departPos="430" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4350"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="7050"/>
    </vehicle>
    <vehicle id="c06.1" type="metro" depart="1800" departPos="320" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4350"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="7050"/>
    </vehicle>
    <vehicle id="c06.2" type="metro" depart="1800" departPos="210" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4350"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="7050"/>
    </vehicle>
    <vehicle id="c07.0" type="metro" depart="2100" departPos="430" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4650"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="7350"/>
    </vehicle>
    <vehicle id="c07.1" type="metro" depart="2100" departPos="320" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4650"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="7350"/>
    </vehicle>
    <vehicle id="c07.2" type="metro" depart="2100" departPos="210" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4650"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="7350"/>
    </vehicle>
    <vehicle id="c08.0" type="metro" depart="2400" departPos="430" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4950"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="7650"/>
    </vehicle>
    <vehicle id="c08.1" type="metro" depart="2400" departPos="320" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4950"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="7650"/>
    </vehicle>
    <vehicle id="c08.2" type="metro" depart="2400" departPos="210" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <route edges="e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27 pW -pW e00 e01 e02 e03 e04 e05 e06 e07 e08 e09 e10 e11 e12 e13 e14 e15 e16 e17 e18 e19 e20 e21 e22 e23 e24 e25 e26 e27 pE -pE w00 w01 w02 w03 w04 w05 w06 w07 w08 w09 w10 w11 w12 w13 w14 w15 w16 w17 w18 w19 w20 w21 w22 w23 w24 w25 w26 w27"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="4950"/>
        <stop busStop="S01_E" duration="30"/>
        <stop busStop="S02_E" duration="25"/>
        <stop busStop="S03_E" duration="35"/>
        <stop busStop="S04_E" duration="28"/>
        <stop busStop="S05_E" duration="40"/>
        <stop busStop="S06_E" duration="32"/>
        <stop busStop="S07_E" duration="27"/>
        <stop busStop="S08_E" duration="38"/>
        <stop busStop="S09_E" duration="25"/>
        <stop busStop="S10_E" duration="33"/>
        <stop busStop="S11_E" duration="30"/>
        <stop busStop="S12_E" duration="40"/>
        <stop busStop="S12_W" duration="40"/>
        <stop busStop="S11_W" duration="30"/>
        <stop busStop="S10_W" duration="33"/>
        <stop busStop="S09_W" duration="25"/>
        <stop busStop="S08_W" duration="38"/>
        <stop busStop="S07_W" duration="27"/>
        <stop busStop="S06_W" duration="32"/>
        <stop busStop="S05_W" duration="40"/>
        <stop busStop="S04_W" duration="28"/>
        <stop busStop="S03_W" duration="35"/>
        <stop busStop="S02_W" duration="25"/>
        <stop busStop="S01_W" duration="30" until="7650"/>
    </vehicle>
</routes>
