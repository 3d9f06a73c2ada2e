<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Reach" uuid="0B7E55C2-8D2A-4F0E-9C6B-5A1D2E3F4A01" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="MaxForce" type="::armarx::FloatVariantData" docType="float" optional="no">
			<DefaultValue profile="Armar3Real" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":20}}' docValue="20"/>
		</Parameter>
		<Parameter name="Speed" type="::armarx::FloatVariantData" docType="float" optional="no">
			<DefaultValue profile="Armar3Simulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.5}}' docValue="0.5"/>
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

