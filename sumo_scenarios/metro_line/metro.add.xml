<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <trainStop id="S01_E" name="Westpark" lane="e01_0" startPos="90" endPos="430"/>
    <trainStop id="S02_E" name="Mill Street" lane="e03_0" startPos="150" endPos="490"/>
    <trainStop id="S03_E" name="Cathedral" lane="e05_0" startPos="250" endPos="590"/>
    <trainStop id="S04_E" name="Market Square" lane="e07_0" startPos="20" endPos="360"/>
    <trainStop id="S05_E" name="Central" lane="e09_0" startPos="350" endPos="690"/>
    <trainStop id="S06_E" name="University" lane="e11_0" startPos="175" endPos="515"/>
    <trainStop id="S07_E" name="Riverside" lane="e15_0" startPos="322" endPos="662"/>
    <trainStop id="S08_E" name="Harbour Gate" lane="e17_0" startPos="50" endPos="390"/>
    <trainStop id="S09_E" name="Old Town" lane="e19_0" startPos="300" endPos="640"/>
    <trainStop id="S10_E" name="Stadium" lane="e21_0" startPos="20" endPos="360"/>
    <trainStop id="S11_E" name="Airport Road" lane="e23_0" startPos="375" endPos="715"/>
    <trainStop id="S12_E" name="East Terminal" lane="e25_0" startPos="200" endPos="540"/>
    <trainStop id="S01_W" name="Westpark" lane="w25_0" startPos="150" endPos="490"/>
    <trainStop id="S02_W" name="Mill Street" lane="w23_0" startPos="250" endPos="590"/>
    <trainStop id="S03_W" name="Cathedral" lane="w21_0" startPos="20" endPos="360"/>
    <trainStop id="S04_W" name="Market Square" lane="w19_0" startPos="350" endPos="690"/>
    <trainStop id="S05_W" name="Central" lane="w17_0" startPos="175" endPos="515"/>
    <trainStop id="S06_W" name="University" lane="w15_0" startPos="438" endPos="778"/>
    <trainStop id="S07_W" name="Riverside" lane="w11_0" startPos="50" endPos="390"/>
    <trainStop id="S08_W" name="Harbour Gate" lane="w09_0" startPos="300" endPos="640"/>
    <trainStop id="S09_W" name="Old Town" lane="w07_0" startPos="20" endPos="360"/>
    <trainStop id="S10_W" name="Stadium" lane="w05_0" startPos="375" endPos="715"/>
    <trainStop id="S11_W" name="Airport Road" lane="w03_0" startPos="200" endPos="540"/>
    <trainStop id="S12_W" name="East Terminal" lane="w01_0" startPos="560" endPos="900"/>
</additional>
