<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<StatechartTest name="Counts" group="../../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo">
		<Input name="max" value="3"/>
		<Input name="max" value="4"/>
		<ExpectEndState name="Done"/>
		<ExpectEndState name="Done"/>
	</StatechartTest>
	<StatechartTest name="Counts" group="../../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo"/>
</StatechartTests>
