<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PhaseLeaf" uuid="76A7E27D-840D-4344-8AD2-7A311506B34E" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Finished"/>
	</Events>
	<Transitions/>
</State>

