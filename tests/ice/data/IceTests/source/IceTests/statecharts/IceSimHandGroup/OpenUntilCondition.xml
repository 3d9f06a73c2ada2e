<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="OpenUntilCondition" uuid="1CE00000-0000-4000-8000-0000000000D3" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="finger" type="::armarx::StringVariantData" docType="string" optional="no"/>
		<Parameter name="openedAbove" type="::armarx::FloatVariantData" docType="float" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="before" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="atEvent" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="pid" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Opened"/>
	</Events>
	<Transitions/>
</State>
