<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Greet" uuid="A7A7C0DE-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="Name" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="Greeting" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Success"/>
		<Event name="Empty"/>
	</Events>
	<Transitions/>
</State>
