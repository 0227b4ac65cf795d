<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <connection from="e27" to="pE"/>
    <connection from="pE" to="-pE"/>
    <connection from="-pE" to="w00"/>
    <connection from="w27" to="pW"/>
    <connection from="pW" to="-pW"/>
    <connection from="-pW" to="e00"/>
</connections>
