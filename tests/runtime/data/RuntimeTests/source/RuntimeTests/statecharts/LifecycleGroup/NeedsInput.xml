<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="NeedsInput" uuid="C86C2D60-B292-400C-9F1F-7CDBBDC2F55B" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="required" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Ok"/>
	</Events>
	<Transitions/>
</State>

