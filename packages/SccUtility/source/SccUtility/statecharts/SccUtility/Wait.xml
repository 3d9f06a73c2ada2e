<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Wait" uuid="5CC0A17E-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="durationMs" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Success">
			<Description>Fired when durationMs milliseconds have passed</Description>
		</Event>
	</Events>
	<Transitions/>
</State>

