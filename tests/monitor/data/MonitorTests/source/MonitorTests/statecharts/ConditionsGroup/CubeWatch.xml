<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CubeWatch" uuid="5CC0F022-0000-4000-8000-00000000B002" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="sideways" type="::armarx::FloatVariantData" docType="float" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Moved">
			<Description>The cube was pushed sideways (to y below $sideways mm) and is still on the table</Description>
		</Event>
		<Event name="TooLate">
			<Description>No push seen in 8 s of simulated time</Description>
		</Event>
	</Events>
	<Transitions/>
	<Conditions>
		<Condition event="Moved" expression="ObjectMemoryObserver.cube.y smaller($sideways) &amp;&amp; !ObjectMemoryObserver.cube.z smaller(100)"/>
	</Conditions>
	<Timeout event="TooLate" ms="8000"/>
</State>

