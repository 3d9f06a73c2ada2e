<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Hidden" uuid="D0D0D0D0-0000-4000-8000-000000000011" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done"/>
	</Events>
	<Transitions/>
</State>

