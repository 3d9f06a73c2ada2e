<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Greet" uuid="7B1C0000-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="name" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="greeting" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="origin" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done"/>
	</Events>
	<Transitions/>
</State>
