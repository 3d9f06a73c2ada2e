<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PlainLeaf" uuid="5B0E8C36-3F0B-4C43-9E61-0A7B2F1B6C11" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="x" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="out" type="::armarx::IntVariantData" docType="int" optional="yes">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":9}}' docValue="9"/>
		</Parameter>
	</OutputParameters>
	<LocalParameters>
		<Parameter name="count" type="::armarx::IntVariantData" docType="int" optional="yes">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":5}}' docValue="5"/>
		</Parameter>
	</LocalParameters>
	<Substates/>
	<Events>
		<Event name="Go"/>
		<Event name="Back"/>
		<Event name="Stop"/>
	</Events>
	<Transitions/>
</State>
