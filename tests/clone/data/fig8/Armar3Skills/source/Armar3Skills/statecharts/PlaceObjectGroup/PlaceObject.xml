<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PlaceObject" uuid="A3000000-0000-4000-8000-000000000031" width="1200" height="700" type="Normal State">
	<InputParameters>
		<Parameter name="steps" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":2}}' docValue="2"/>
			<DefaultValue profile="Armar3Simulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":4}}' docValue="4"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="reached" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Close" refuuid="A3000000-0000-4000-8000-000000000002" proxyName="HandGroupRemoteStateOfferer" left="50" top="250" boundingSquareSize="150"/>
		<RemoteState name="Open" refuuid="A3000000-0000-4000-8000-000000000001" proxyName="HandGroupRemoteStateOfferer" left="550" top="250" boundingSquareSize="150"/>
		<RemoteState name="Pause" refuuid="5CC0A17E-0000-4000-8000-000000000001" proxyName="SccUtilityRemoteStateOfferer" left="800" top="250" boundingSquareSize="150"/>
		<RemoteState name="Servo" refuuid="A3000000-0000-4000-8000-000000000021" proxyName="VisualServoGroupRemoteStateOfferer" left="300" top="250" boundingSquareSize="150"/>
		<EndState name="Success" event="Success" left="1000" top="250" boundingSquareSize="150"/>
	</Substates>
	<Events/>
	<StartState substateName="Close">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Close" to="Servo" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="steps" to="steps"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Open" to="Pause" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Value" from="" to="durationMs" value='1'/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Pause" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Servo" to="Open" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="reached" to="reached"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

