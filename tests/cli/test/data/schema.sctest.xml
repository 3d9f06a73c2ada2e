<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<StatechartTest name="Counts" group="../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="soon">
		<ExpectOutcome value="passed"/>
		<ExpectVisit state="Count" count="3"/>
	</StatechartTest>
</StatechartTests>
