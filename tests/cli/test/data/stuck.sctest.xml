<?xml version="1.0" encoding="utf-8"?>
<!-- The counter loop, whose group SccUtility runs in an offerer: when the offerer never
     answers, scc run waits for it (20 s) and never gets to the chart. -->
<StatechartTests>
	<StatechartTest name="OffererNeverAnswers" group="../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="300">
		<ExpectEndState name="Done"/>
	</StatechartTest>
</StatechartTests>
