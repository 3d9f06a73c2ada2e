<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Welcome" uuid="EAB40BC2-F2A1-4454-80A9-8EF28CAF83F0" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="name" type="::armarx::StringVariantData" docType="string" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"world"}}' docValue="world"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="greeting" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<LocalState name="Greet" refuuid="030BCC8E-7310-413D-A51D-27793DD6294B" left="100" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Greet">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="name" to="name"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Greet" to="Success" eventName="Done">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="greeting" to="greeting"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

