<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Idle" uuid="9DEFE87D-8CD1-4FA3-84AE-F2D669E5AF75" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Go"/>
		<Event name="Stop"/>
	</Events>
	<Transitions/>
</State>

