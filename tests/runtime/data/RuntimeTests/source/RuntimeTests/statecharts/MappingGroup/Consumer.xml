<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Consumer" uuid="F31B4E7D-6BFF-42B6-BEF4-EEC381DD7E5E" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="a" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="b" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="c" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="d" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="e" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="fromDatafield" type="::armarx::FloatVariantData" docType="float" optional="yes"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="rDatafield" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="ra" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="rb" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="rc" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="rd" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="re" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done"/>
	</Events>
	<Transitions/>
</State>

