<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Stoppable" uuid="11480000-0000-4000-8000-000000000011" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="count" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="result" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done"/>
	</Events>
	<Transitions/>
</State>
