<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Guarded" uuid="FF8EBA99-FD7A-469F-89A3-B8723504528C" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="n" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="result" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Failed" event="Failed" left="100" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="250" top="200" boundingSquareSize="100"/>
		<RemoteState name="Work" refuuid="3DCDBF8C-B6EF-4A19-B276-80F0E5516FCD" proxyName="RemoteCalleeGroupRemoteStateOfferer" left="400" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Impatient"/>
	</Events>
	<StartState substateName="Work">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="n" to="n"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Work" to="Success" eventName="Done">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="doubled" to="result"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Work" to="Failed" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
	<Timeout event="Impatient" ms="200"/>
</State>

