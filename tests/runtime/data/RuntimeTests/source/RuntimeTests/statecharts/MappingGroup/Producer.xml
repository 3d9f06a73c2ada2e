<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Producer" uuid="21C8DAD4-123C-47C8-B977-F07D97D11882" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="in" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="offset" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="out" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Produced"/>
	</Events>
	<Transitions/>
</State>

