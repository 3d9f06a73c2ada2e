<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PickAndPlace" uuid="5C0B0005-0000-4000-8000-0000000000A5" width="1200" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="chain" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The arm's kinematic chain</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Arm"}}' docValue="Arm"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightArm"}}' docValue="RightArm"/>
		</Parameter>
		<Parameter name="graspOffset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>TCP relative to the object's centre when grasped (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":0}}}' docValue="(0, 0, 0)"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":-15,"y":-10,"z":19}}}' docValue="(-15, -10, 19)"/>
		</Parameter>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The hand that grasps it</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Gripper"}}' docValue="Gripper"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightHand"}}' docValue="RightHand"/>
		</Parameter>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object to move</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"cube"}}' docValue="cube"/>
		</Parameter>
		<Parameter name="orientation" type="::armarx::BoolVariantData" docType="bool" optional="no">
			<Description>Control the TCP's orientation too (the YouBot's 5-DOF arm: no)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":false}}' docValue="false"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":false}}' docValue="false"/>
		</Parameter>
		<Parameter name="place" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Where the object's centre goes (mm, global): on the table, 260 mm from the first joint turned by -0.5 rad</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":378.2,"y":-124.7,"z":120}}}' docValue="(378.2, -124.7, 120)"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="heldObject" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>What the hand grasped</Description>
		</Parameter>
		<Parameter name="objectPosition" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Where the object is at the end (mm)</Description>
		</Parameter>
	</OutputParameters>
	<LocalParameters>
		<Parameter name="heldObject" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>From GraspObject</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":""}}' docValue=""/>
		</Parameter>
	</LocalParameters>
	<Substates>
		<LocalState name="Pick" refuuid="5C0B0101-0000-4000-8000-000000000101" left="100" top="200" boundingSquareSize="120"/>
		<LocalState name="Put" refuuid="5C0B0102-0000-4000-8000-000000000102" left="400" top="200" boundingSquareSize="120"/>
		<LocalState name="Locate" refuuid="5C0B0004-0000-4000-8000-0000000000A4" left="700" top="200" boundingSquareSize="120"/>
		<EndState name="Success" event="Success" left="1300" top="200" boundingSquareSize="100"/>
		<EndState name="Failure" event="Failure" left="1300" top="400" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Success">
			<Description>The skill did what it was asked</Description>
		</Event>
		<Event name="Failure">
			<Description>It could not (the event's reason says why)</Description>
		</Event>
	</Events>
	<StartState substateName="Pick">
		<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="orientation" to="orientation"/>
				<ParameterMapping sourceType="Parent" from="graspOffset" to="graspOffset"/>
				<ParameterMapping sourceType="Parent" from="object" to="object"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Pick" to="Put" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="orientation" to="orientation"/>
				<ParameterMapping sourceType="Parent" from="graspOffset" to="graspOffset"/>
				<ParameterMapping sourceType="Parent" from="place" to="place"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal>
				<ParameterMapping sourceType="Output" from="heldObject" to="heldObject"/>
			</ParameterMappingsToParentsLocal>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Put" to="Locate" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="object" to="object"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Locate" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="position" to="objectPosition"/>
				<ParameterMapping sourceType="Parent" from="heldObject" to="heldObject"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Pick" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Put" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Locate" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>
