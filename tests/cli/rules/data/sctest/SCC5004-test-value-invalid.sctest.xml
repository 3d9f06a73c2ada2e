<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<StatechartTest name="Counts" group="../../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo">
		<Input name="max" value='"three"'/>
		<ExpectOutput name="count" value="3.5"/>
	</StatechartTest>
</StatechartTests>
