<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="OpenCloseAndRead" uuid="1CE00000-0000-4000-8000-0000000000D1" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="finger" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="opened" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="closed" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="pid" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done"/>
	</Events>
	<Transitions/>
</State>
