<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Counter" uuid="5CC0A17E-0000-4000-8000-000000000002" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="max" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="value" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="value" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Continue">
			<Description>The output value (input + 1) is below max</Description>
		</Event>
		<Event name="MaxReached">
			<Description>The output value (input + 1) has reached max</Description>
		</Event>
	</Events>
	<Transitions/>
</State>

