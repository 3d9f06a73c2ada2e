<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Commented" uuid="BAD1A2B3-0000-4000-8000-000000000020" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<!-- TODO: add the grasp substates -->
	<Events/>
	<Transitions/>
</State>

