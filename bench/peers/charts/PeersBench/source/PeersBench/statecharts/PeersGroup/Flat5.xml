<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Flat5" uuid="D12F32D1-C1CD-413C-9E73-1F6AC985E7EE" width="1600" height="600" type="Normal State">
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
		<EndState name="Broken" event="Failure" left="1300" top="400" boundingSquareSize="100"/>
		<EndState name="Done" event="Success" left="1300" top="200" boundingSquareSize="100"/>
		<RemoteState name="Empty" refuuid="5CC0A17E-0000-4000-8000-000000000002" proxyName="SccUtilityRemoteStateOfferer" left="100" top="200" boundingSquareSize="100"/>
		<RemoteState name="Open" refuuid="5CC0A17E-0000-4000-8000-000000000002" proxyName="SccUtilityRemoteStateOfferer" left="350" top="200" boundingSquareSize="100"/>
		<RemoteState name="Pause" refuuid="5CC0A17E-0000-4000-8000-000000000002" proxyName="SccUtilityRemoteStateOfferer" left="1100" top="200" boundingSquareSize="100"/>
		<RemoteState name="Playing" refuuid="5CC0A17E-0000-4000-8000-000000000002" proxyName="SccUtilityRemoteStateOfferer" left="850" top="200" boundingSquareSize="100"/>
		<RemoteState name="Stopped" refuuid="5CC0A17E-0000-4000-8000-000000000002" proxyName="SccUtilityRemoteStateOfferer" left="600" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Empty">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="max" to="max"/>
			<ParameterMapping sourceType="Value" from="" to="value" value='0'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Empty" to="Open" eventName="Continue">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="max" to="max"/>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Open" to="Stopped" eventName="Continue">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="max" to="max"/>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Stopped" to="Playing" eventName="Continue">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="max" to="max"/>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Playing" to="Pause" eventName="Continue">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="max" to="max"/>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Pause" to="Empty" eventName="Continue">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="max" to="max"/>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Empty" to="Done" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="count"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Open" to="Done" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="count"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Stopped" to="Done" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="count"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Playing" to="Done" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="count"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Pause" to="Done" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="count"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Playing" to="Broken" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Pause" to="Broken" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

