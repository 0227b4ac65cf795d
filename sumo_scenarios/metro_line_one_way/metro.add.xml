<?xml version="1.0" encoding="UTF-8"?>
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <trainStop id="S01" name="Westpark" lane="e00_S01_0" startPos="100" endPos="440"/> <!-- km 0.270 (platform 100..440 m) -->
    <trainStop id="S02" name="Mill Street" lane="e03_S02_0" startPos="5" endPos="345"/> <!-- km 1.270 (platform 1100..1440 m) -->
    <trainStop id="S03" name="Cathedral" lane="e06_S03_0" startPos="5" endPos="345"/> <!-- km 2.470 (platform 2300..2640 m) -->
    <trainStop id="S04" name="Market Square" lane="e08_S04_0" startPos="5" endPos="345"/> <!-- km 3.130 (platform 2960..3300 m) -->
    <trainStop id="S05" name="Central" lane="e12_S05_0" startPos="5" endPos="345"/> <!-- km 4.530 (platform 4360..4700 m) -->
    <trainStop id="S06" name="University" lane="e15_S06_0" startPos="5" endPos="345"/> <!-- km 5.580 (platform 5410..5750 m) -->
    <trainStop id="S07" name="Riverside" lane="e20_S07_0" startPos="5" endPos="345"/> <!-- km 7.180 (platform 7010..7350 m) -->
    <trainStop id="S08" name="Harbour Gate" lane="e22_S08_0" startPos="5" endPos="345"/> <!-- km 7.980 (platform 7810..8150 m) -->
    <trainStop id="S09" name="Old Town" lane="e25_S09_0" startPos="5" endPos="345"/> <!-- km 9.280 (platform 9110..9450 m) -->
    <trainStop id="S10" name="Stadium" lane="e27_S10_0" startPos="5" endPos="345"/> <!-- km 9.980 (platform 9810..10150 m) -->
    <trainStop id="S11" name="Airport Road" lane="e31_S11_0" startPos="5" endPos="345"/> <!-- km 11.430 (platform 11260..11600 m) -->
    <trainStop id="S12" name="East Terminal" lane="e35_S12_0" startPos="5" endPos="345"/> <!-- km 12.530 (platform 12360..12700 m) -->
</additional>
