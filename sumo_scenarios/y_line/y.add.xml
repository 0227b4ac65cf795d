<?xml version="1.0" encoding="UTF-8"?>
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <trainStop id="A1" name="Ash Grove" lane="a00_A1_0" startPos="100" endPos="440"/> <!-- km 0.270 (platform 100..440 m) -->
    <trainStop id="A2" name="Abbey Road" lane="a03_A2_0" startPos="5" endPos="345"/> <!-- km 1.270 (platform 1100..1440 m) -->
    <trainStop id="A3" name="Alder Park" lane="a06_A3_0" startPos="5" endPos="345"/> <!-- km 2.470 (platform 2300..2640 m) -->
    <trainStop id="B1" name="Beacon Hill" lane="b00_B1_0" startPos="100" endPos="440"/> <!-- km 1.470 (platform 1300..1640 m) -->
    <trainStop id="B2" name="Brook Lane" lane="b03_B2_0" startPos="5" endPos="345"/> <!-- km 2.470 (platform 2300..2640 m) -->
    <trainStop id="T1" name="Junction Square" lane="t01_T1_0" startPos="5" endPos="345"/> <!-- km 4.130 (platform 3960..4300 m) -->
    <trainStop id="T2" name="Town Hall" lane="t04_T2_0" startPos="5" endPos="345"/> <!-- km 5.270 (platform 5100..5440 m) -->
    <trainStop id="T3" name="Theatre" lane="t07_T3_0" startPos="5" endPos="345"/> <!-- km 6.430 (platform 6260..6600 m) -->
    <trainStop id="T4" name="Tower Bridge" lane="t10_T4_0" startPos="5" endPos="345"/> <!-- km 7.570 (platform 7400..7740 m) -->
    <trainStop id="C1" name="Canal Street" lane="c02_C1_0" startPos="5" endPos="345"/> <!-- km 9.070 (platform 8900..9240 m) -->
    <trainStop id="C2" name="Castle Gate" lane="c05_C2_0" startPos="5" endPos="345"/> <!-- km 10.220 (platform 10050..10390 m) -->
    <trainStop id="D1" name="Docklands" lane="d02_D1_0" startPos="5" endPos="345"/> <!-- km 9.070 (platform 8900..9240 m) -->
    <trainStop id="D2" name="Dunes" lane="d05_D2_0" startPos="5" endPos="345"/> <!-- km 10.220 (platform 10050..10390 m) -->
</additional>
