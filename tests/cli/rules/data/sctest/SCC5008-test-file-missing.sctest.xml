<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<PackagePath dir="../NoSuchPackage"/>
	<StatechartTest name="Counts" group="../../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" scene="../../../../../examples/robots/youbot.scene.json"/>
</StatechartTests>
