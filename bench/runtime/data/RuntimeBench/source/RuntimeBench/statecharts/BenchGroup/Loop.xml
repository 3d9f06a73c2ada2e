<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Loop" uuid="6DF3085D-CE04-46EC-9C46-50DAF9CB3A8D" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="n" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":1}}' docValue="1"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Success" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Self" refuuid="DCA26C68-24FB-49A3-B57C-865AD1517E74" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Self">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="n" to="n"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Self" to="Self" eventName="Go">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="n" to="n"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Self" to="Done" eventName="Stop">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

