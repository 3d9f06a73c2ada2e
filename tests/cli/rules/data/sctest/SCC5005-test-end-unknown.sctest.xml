<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<StatechartTest name="Counts" group="../../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo">
		<ExpectEndState name="Dne"/>
		<ExpectEvent name="Done"/>
	</StatechartTest>
	<StatechartTest name="Compares" group="SccUtility" state="Compare">
		<ExpectEndState name="Bigger"/>
	</StatechartTest>
</StatechartTests>
