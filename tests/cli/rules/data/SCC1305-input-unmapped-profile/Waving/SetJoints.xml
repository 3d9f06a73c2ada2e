<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="SetJoints" uuid="F61FA9BC-2939-40FB-B680-0B283F8A97D0" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="JointTargetPose" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<DefaultValue profile="TEOSimulation" value='{"map":{"LeftFrontalShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.72}},"LeftSaggitalShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.3}},"LeftAxialShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.73}}},"type":"::armarx::StringValueMapBase"}' docValue="LeftAxialShoulder: -0.730000019073486\nLeftFrontalShoulder: -0.720000028610229\nLeftSaggitalShoulder: 0.300000011920929\n"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Failure">
			<Description>Event for statechart-internal failures or optionally user-code failures</Description>
		</Event>
		<Event name="OnPoseReached"/>
	</Events>
	<Transitions/>
</State>

