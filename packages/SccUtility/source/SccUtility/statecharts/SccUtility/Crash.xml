<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Crash" uuid="5CC0A17E-0000-4000-8000-000000000005" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="afterMs" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="mode" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events/>
	<Transitions/>
</State>

