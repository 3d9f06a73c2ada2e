<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CountJoints" uuid="1CE00000-0000-4000-8000-0000000000C1" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters>
		<Parameter name="joints" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done"/>
	</Events>
	<Transitions/>
</State>
