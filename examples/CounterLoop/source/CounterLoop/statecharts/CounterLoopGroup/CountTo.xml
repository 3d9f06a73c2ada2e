<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CountTo" uuid="10B05BA5-0B92-46FE-89CD-5600B973EC91" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="max" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":10}}' docValue="10"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="count" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Count" refuuid="5CC0A17E-0000-4000-8000-000000000002" proxyName="SccUtilityRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
		<EndState name="Done" event="Success" left="500" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Count">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="max" to="max"/>
			<ParameterMapping sourceType="Value" from="" to="value" value='0'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Count" to="Count" eventName="Continue">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="max" to="max"/>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="200" posY="120"/>
			</SupportPoints>
		</Transition>
		<Transition from="Count" to="Done" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="count"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

