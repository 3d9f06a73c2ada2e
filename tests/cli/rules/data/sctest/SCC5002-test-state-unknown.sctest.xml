<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<StatechartTest name="Counts" group="../../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountsTo"/>
</StatechartTests>
