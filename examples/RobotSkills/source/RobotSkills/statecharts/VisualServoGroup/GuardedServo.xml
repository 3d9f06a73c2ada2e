<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="GuardedServo" uuid="5C0B5E40-0000-4000-8000-000000000002" width="1000" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="chain" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The kinematic chain whose TCP moves</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightArm"}}' docValue="RightArm"/>
		</Parameter>
		<Parameter name="forceThreshold" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Collision once the force on the sensor exceeds its reading at entry by this much (N)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":8.0}}' docValue="8.0"/>
		</Parameter>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object of ObjectMemory to servo to</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"cube"}}' docValue="cube"/>
		</Parameter>
		<Parameter name="offset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Passed to VisualServo: the grasp pose relative to the object (global, mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0.0,"y":0.0,"z":0.0}}}' docValue="0 0 0"/>
		</Parameter>
		<Parameter name="sensor" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The force/torque sensor of the chain's hand</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"FT R"}}' docValue="FT R"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Passed to VisualServo (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":10000}}' docValue="10000"/>
		</Parameter>
		<Parameter name="tolerance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Success once the TCP is this close to the target (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":5.0}}' docValue="5.0"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="offset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The offset this approach servoed to (its input)</Description>
		</Parameter>
		<Parameter name="restForce" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The sensor's reading at entry, turned into the global frame (N): what CorrectGrasp subtracts</Description>
		</Parameter>
		<Parameter name="tcpPosition" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Where the TCP is when the state is left (global, mm)</Description>
		</Parameter>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Failure" event="Failure" left="600" top="350" boundingSquareSize="100"/>
		<LocalState name="Servo" refuuid="5C0B5E40-0000-4000-8000-000000000001" left="250" top="200" boundingSquareSize="120"/>
		<EndState name="Success" event="Success" left="600" top="150" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Success">
			<Description>The skill did what it was asked</Description>
		</Event>
		<Event name="Failure">
			<Description>It could not (the event's reason says why)</Description>
		</Event>
		<Event name="Collision">
			<Description>The force on the sensor exceeded the threshold: the servo was interrupted</Description>
		</Event>
	</Events>
	<StartState substateName="Servo">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
			<ParameterMapping sourceType="Parent" from="object" to="object"/>
			<ParameterMapping sourceType="Parent" from="offset" to="offset"/>
			<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
			<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Servo" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Servo" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="tcpPosition" to="tcpPosition"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

