<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Fail" uuid="5CC0A17E-0000-4000-8000-000000000004" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="reason" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Failure">
			<Description>Always: the state fails with reason as the event parameter</Description>
		</Event>
	</Events>
	<Transitions/>
</State>

