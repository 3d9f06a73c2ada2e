<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="NextPlanStep" uuid="9A11E000-0000-4000-8000-000000000011" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="index" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="plan" type="::armarx::SingleTypeVariantListBase(::armarx::StringVariantData)" docType="List(string)" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="height" type="::armarx::FloatVariantData" docType="float" optional="yes"/>
		<Parameter name="next" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="yes"/>
		<Parameter name="proxyName" type="::armarx::StringVariantData" docType="string" optional="yes"/>
		<Parameter name="stateName" type="::armarx::StringVariantData" docType="string" optional="yes"/>
		<Parameter name="target" type="::armarx::StringVariantData" docType="string" optional="yes"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="PlanDone"/>
		<Event name="Step"/>
	</Events>
	<Transitions/>
</State>
