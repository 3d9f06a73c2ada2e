<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Approach" uuid="6E0C1A47-3B8E-4E6B-9A51-0F5C3C7A1B01" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="ApproachSpeed" type="::armarx::FloatVariantData" docType="float" optional="no">
			<DefaultValue profile="Armar3Base" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.25}}' docValue="0.25"/>
		</Parameter>
		<Parameter name="HandName" type="::armarx::StringVariantData" docType="string" optional="no">
			<DefaultValue profile="Armar3Base" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"TCP R"}}' docValue="TCP R"/>
		</Parameter>
		<Parameter name="Retries" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue profile="Armar3Base" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":3}}' docValue="3"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Success"/>
	</Events>
	<Transitions/>
</State>

