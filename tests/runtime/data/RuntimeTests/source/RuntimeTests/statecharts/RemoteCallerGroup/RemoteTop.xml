<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="RemoteTop" uuid="839B3F59-DAE0-4411-829C-D198A7F08815" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="n" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":21}}' docValue="21"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="result" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Failed" event="Failed" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Guard" refuuid="FF8EBA99-FD7A-469F-89A3-B8723504528C" left="250" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="400" top="200" boundingSquareSize="100"/>
		<EndState name="TooSlow" event="TooSlow" left="550" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Guard">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="n" to="n"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Guard" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="result" to="result"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Guard" to="Failed" eventName="Failed">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Guard" to="TooSlow" eventName="Impatient">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

