<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<StatechartTest name="Counts" group="../../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo">
		<Input name="maximum" value="3"/>
		<ExpectOutput name="counted" value="3"/>
	</StatechartTest>
</StatechartTests>
