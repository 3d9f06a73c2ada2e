<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Measure" uuid="1CE00000-0000-4000-8000-000000000031" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="blob" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="echo" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="length" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done"/>
	</Events>
	<Transitions/>
</State>
