<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Huge" uuid="BAD1A2B3-0000-4000-8000-000000000040" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="distance" type="::armarx::DoubleVariantData" docType="double" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::DoubleVariantData","value":1e400}}' docValue="1e400"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events/>
	<Transitions/>
</State>
