<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<StatechartTest name="ByName" group="CounterLopGroup" state="CountTo"/>
	<StatechartTest name="ByFile" group="../../../../../examples/CounterLoop/CounterLoopGroup.scgxml" state="CountTo"/>
</StatechartTests>
