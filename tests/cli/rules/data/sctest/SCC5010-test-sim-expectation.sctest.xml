<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<StatechartTest name="Counts" group="../../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo">
		<ExpectObject name="cube" position='{"x":390,"y":0,"z":120}'/>
		<ExpectJoint name="arm_joint_1" value="0.5" tolerance="0.01"/>
	</StatechartTest>
</StatechartTests>
