<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="ReactiveGrasp" uuid="5C0B5E40-0000-4000-8000-000000000004" width="1000" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="chain" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The kinematic chain whose TCP moves</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightArm"}}' docValue="RightArm"/>
		</Parameter>
		<Parameter name="clearance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>How far each correction moves the grasp pose away from the obstacle (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":40.0}}' docValue="40.0"/>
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
			<Description>The first grasp pose relative to the object (global, mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0.0,"y":0.0,"z":0.0}}}' docValue="0 0 0"/>
		</Parameter>
		<Parameter name="sensor" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The force/torque sensor of the chain's hand</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"FT R"}}' docValue="FT R"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Each approach's timeout (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":10000}}' docValue="10000"/>
		</Parameter>
		<Parameter name="tolerance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Success once the TCP is this close to the target (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":5.0}}' docValue="5.0"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="offset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The grasp pose relative to the object that was reached (global, mm)</Description>
		</Parameter>
		<Parameter name="tcpPosition" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Where the TCP is when the state is left (global, mm)</Description>
		</Parameter>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<LocalState name="Approach" refuuid="5C0B5E40-0000-4000-8000-000000000002" left="250" top="200" boundingSquareSize="120"/>
		<LocalState name="Correct" refuuid="5C0B5E40-0000-4000-8000-000000000003" left="250" top="400" boundingSquareSize="120"/>
		<EndState name="Failure" event="Failure" left="650" top="400" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="650" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Success">
			<Description>The skill did what it was asked</Description>
		</Event>
		<Event name="Failure">
			<Description>It could not (the event's reason says why)</Description>
		</Event>
	</Events>
	<StartState substateName="Approach">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
			<ParameterMapping sourceType="Parent" from="object" to="object"/>
			<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
			<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
			<ParameterMapping sourceType="Parent" from="sensor" to="sensor"/>
			<ParameterMapping sourceType="Parent" from="forceThreshold" to="forceThreshold"/>
			<ParameterMapping sourceType="Parent" from="offset" to="offset"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Approach" to="Correct" eventName="Collision">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="sensor" to="sensor"/>
				<ParameterMapping sourceType="Parent" from="clearance" to="clearance"/>
				<ParameterMapping sourceType="Output" from="offset" to="offset"/>
				<ParameterMapping sourceType="Output" from="restForce" to="restForce"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Approach" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Approach" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="offset" to="offset"/>
				<ParameterMapping sourceType="Output" from="tcpPosition" to="tcpPosition"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Correct" to="Approach" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="object" to="object"/>
				<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
				<ParameterMapping sourceType="Parent" from="sensor" to="sensor"/>
				<ParameterMapping sourceType="Parent" from="forceThreshold" to="forceThreshold"/>
				<ParameterMapping sourceType="Output" from="offset" to="offset"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Correct" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

