<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="MainState" uuid="DB48E15A-C6A5-4FA4-AFBD-53DBBB8C39B8" width="981.667" height="595.833" type="Normal State">
	<InputParameters>
		<Parameter name="JointValueMapFinalPose" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<DefaultValue profile="TEOSimulation" value='{"map":{"LeftFrontalShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0}},"LeftSaggitalShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0}},"LeftAxialShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0}},"LeftFrontalElbow":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0}}},"type":"::armarx::StringValueMapBase"}' docValue="LeftAxialShoulder: 0\nLeftFrontalElbow: 0\nLeftFrontalShoulder: 0\nLeftSaggitalShoulder: 0\n"/>
		</Parameter>
		<Parameter name="JointValueMapInitPose" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<DefaultValue profile="TEOSimulation" value='{"map":{"LeftFrontalShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.72}},"LeftSaggitalShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.3}},"LeftAxialShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.73}},"LeftFrontalElbow":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-1}}},"type":"::armarx::StringValueMapBase"}' docValue="LeftAxialShoulder: -0.730000019073486\nLeftFrontalElbow: -1\nLeftFrontalShoulder: -0.720000028610229\nLeftSaggitalShoulder: 0.300000011920929\n"/>
		</Parameter>
		<Parameter name="JointValueMapWaveBack" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<DefaultValue profile="TEOSimulation" value='{"map":{"LeftFrontalElbow":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.7}}},"type":"::armarx::StringValueMapBase"}' docValue="LeftFrontalElbow: -0.699999988079071\n"/>
		</Parameter>
		<Parameter name="JointValueMapWaveFwd" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<DefaultValue profile="TEOSimulation" value='{"map":{"LeftFrontalElbow":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.35}}},"type":"::armarx::StringValueMapBase"}' docValue="LeftFrontalElbow: -0.349999994039536\n"/>
		</Parameter>
		<Parameter name="JointVelocityMapWaveBack" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<DefaultValue profile="TEOSimulation" value='{"map":{"LeftFrontalElbow":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.5}}},"type":"::armarx::StringValueMapBase"}' docValue="LeftFrontalElbow: 0.5\n"/>
		</Parameter>
		<Parameter name="JointVelocityMapWaveFwd" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<DefaultValue profile="TEOSimulation" value='{"map":{"LeftFrontalElbow":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.5}}},"type":"::armarx::StringValueMapBase"}' docValue="LeftFrontalElbow: -0.5\n"/>
		</Parameter>
		<Parameter name="counterMaxValue" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue profile="TEOSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":5}}' docValue="5"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters>
		<Parameter name="counterId" type="::armarx::ChannelRefBase" docType="ChannelRef" optional="no"/>
	</LocalParameters>
	<Substates>
		<LocalState name="CounterState" refuuid="2E1E325E-8BC7-4D8B-B00A-99D4E67A8BAF" left="30" top="266.167" boundingSquareSize="100.002"/>
		<EndState name="Failure" event="Failure" left="851.665" top="332.833" boundingSquareSize="100.002"/>
		<LocalState name="FinalPose" refuuid="B15A79A8-9606-48FD-8FCF-DD4DC59794F4" left="374.167" top="171.167" boundingSquareSize="100.002"/>
		<LocalState name="InitPose" refuuid="B15A79A8-9606-48FD-8FCF-DD4DC59794F4" left="374.167" top="490.333" boundingSquareSize="100.002"/>
		<EndState name="Success" event="Success" left="661.667" top="198.667" boundingSquareSize="100.002"/>
		<LocalState name="WaveBack" refuuid="CDB4D778-F9F7-46D5-A81C-89523A2D94F4" left="374.167" top="319.5" boundingSquareSize="100.002"/>
		<LocalState name="WaveFwd" refuuid="CDB4D778-F9F7-46D5-A81C-89523A2D94F4" left="661.667" top="418.667" boundingSquareSize="100.002"/>
	</Substates>
	<Events>
		<Event name="Failure">
			<Description>Event for statechart-internal failures or optionally user-code failures</Description>
		</Event>
	</Events>
	<StartState substateName="InitPose">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="JointValueMapInitPose" to="JointTargetPose"/>
		</ParameterMappings>
		<SupportPoints>
			<SupportPoint posX="92.2292" posY="528.333"/>
			<SupportPoint posX="134.208" posY="528.333"/>
			<SupportPoint posX="282.117" posY="528.333"/>
			<SupportPoint posX="365.342" posY="528.333"/>
		</SupportPoints>
	</StartState>
	<Transitions>
		<Transition from="CounterState" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="130.208" posY="299.933"/>
				<SupportPoint posX="135.2" posY="299.617"/>
				<SupportPoint posX="140.2" posY="299.35"/>
				<SupportPoint posX="145" posY="299.167"/>
				<SupportPoint posX="231.6" posY="295.8"/>
				<SupportPoint posX="253.375" posY="296.583"/>
				<SupportPoint posX="340" posY="299.167"/>
				<SupportPoint posX="528" posY="304.783"/>
				<SupportPoint posX="575.5" posY="308.217"/>
				<SupportPoint posX="761.667" posY="335"/>
				<SupportPoint posX="795.242" posY="339.833"/>
				<SupportPoint posX="803.85" posY="340.575"/>
				<SupportPoint posX="836.667" posY="349.167"/>
				<SupportPoint posX="838.958" posY="349.767"/>
				<SupportPoint posX="841.292" posY="350.408"/>
				<SupportPoint posX="843.633" posY="351.075"/>
			</SupportPoints>
		</Transition>
		<Transition from="CounterState" to="FinalPose" eventName="MaxCountReached">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="JointValueMapFinalPose" to="JointTargetPose"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="130.042" posY="271.817"/>
				<SupportPoint posX="134.983" posY="269.283"/>
				<SupportPoint posX="140.017" posY="266.95"/>
				<SupportPoint posX="145" posY="265"/>
				<SupportPoint posX="218.125" posY="236.383"/>
				<SupportPoint posX="308.033" posY="221.767"/>
				<SupportPoint posX="365.517" posY="214.8"/>
			</SupportPoints>
		</Transition>
		<Transition from="CounterState" to="WaveBack" eventName="MaxCountNotReached">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="JointValueMapWaveBack" to="JointTargetPose"/>
				<ParameterMapping sourceType="Parent" from="JointVelocityMapWaveBack" to="JointTargetVelocity"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="130.308" posY="321.3"/>
				<SupportPoint posX="135.242" posY="322.683"/>
				<SupportPoint posX="140.192" posY="323.95"/>
				<SupportPoint posX="145" posY="325"/>
				<SupportPoint posX="220.275" posY="341.442"/>
				<SupportPoint posX="308.933" posY="349.983"/>
				<SupportPoint posX="365.608" posY="354.1"/>
			</SupportPoints>
		</Transition>
		<Transition from="WaveFwd" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="761.942" posY="442.033"/>
				<SupportPoint posX="785.15" posY="434.425"/>
				<SupportPoint posX="812.875" posY="424.258"/>
				<SupportPoint posX="836.667" posY="412.5"/>
				<SupportPoint posX="839.108" posY="411.292"/>
				<SupportPoint posX="841.567" posY="410.017"/>
				<SupportPoint posX="844.033" posY="408.683"/>
			</SupportPoints>
		</Transition>
		<Transition from="WaveBack" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="474.35" posY="358.883"/>
				<SupportPoint posX="562.883" posY="361.367"/>
				<SupportPoint posX="748.225" posY="366.558"/>
				<SupportPoint posX="842.733" posY="369.208"/>
			</SupportPoints>
		</Transition>
		<Transition from="FinalPose" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="474.3" posY="191.05"/>
				<SupportPoint posX="542.725" posY="169.067"/>
				<SupportPoint posX="668.583" posY="140.333"/>
				<SupportPoint posX="761.667" posY="186.667"/>
				<SupportPoint posX="819.492" posY="215.45"/>
				<SupportPoint posX="859.667" posY="280.992"/>
				<SupportPoint posX="881.5" posY="325.592"/>
			</SupportPoints>
		</Transition>
		<Transition from="InitPose" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="474.192" posY="540.867"/>
				<SupportPoint posX="542.233" posY="555.55"/>
				<SupportPoint posX="667.333" posY="572.828"/>
				<SupportPoint posX="761.667" posY="530"/>
				<SupportPoint posX="813.008" posY="506.693"/>
				<SupportPoint posX="852.833" posY="454.05"/>
				<SupportPoint posX="876.5" posY="415.675"/>
			</SupportPoints>
		</Transition>
		<Transition from="InitPose" to="WaveFwd" eventName="OnPoseReached">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="JointValueMapWaveFwd" to="JointTargetPose"/>
				<ParameterMapping sourceType="Parent" from="JointVelocityMapWaveFwd" to="JointTargetVelocity"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="474.233" posY="523.827"/>
				<SupportPoint posX="519.842" posY="518.677"/>
				<SupportPoint posX="589.108" posY="508.359"/>
				<SupportPoint posX="646.667" posY="489.167"/>
				<SupportPoint posX="648.942" posY="488.407"/>
				<SupportPoint posX="651.242" posY="487.579"/>
				<SupportPoint posX="653.542" posY="486.697"/>
			</SupportPoints>
		</Transition>
		<Transition from="FinalPose" to="Success" eventName="OnPoseReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="474.458" posY="213.925"/>
				<SupportPoint posX="524.108" posY="218.7"/>
				<SupportPoint posX="600.542" posY="226.058"/>
				<SupportPoint posX="652.975" posY="231.1"/>
			</SupportPoints>
		</Transition>
		<Transition from="WaveBack" to="WaveFwd" eventName="OnPoseReached">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="JointValueMapWaveFwd" to="JointTargetPose"/>
				<ParameterMapping sourceType="Parent" from="JointVelocityMapWaveFwd" to="JointTargetVelocity"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="474.383" posY="391.633"/>
				<SupportPoint posX="485.2" posY="397.95"/>
				<SupportPoint posX="496.858" posY="403.933"/>
				<SupportPoint posX="508.333" posY="408.333"/>
				<SupportPoint posX="566.733" posY="430.725"/>
				<SupportPoint posX="586.242" posY="418.033"/>
				<SupportPoint posX="646.667" posY="434.167"/>
				<SupportPoint posX="648.833" posY="434.75"/>
				<SupportPoint posX="651.042" posY="435.367"/>
				<SupportPoint posX="653.258" posY="436.008"/>
			</SupportPoints>
		</Transition>
		<Transition from="WaveFwd" to="CounterState" eventName="OnPoseReached">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="counterId" to="counterId"/>
				<ParameterMapping sourceType="Parent" from="counterMaxValue" to="counterMaxValue"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="661.383" posY="458.717"/>
				<SupportPoint posX="558.283" posY="460.792"/>
				<SupportPoint posX="315.8" posY="454.1"/>
				<SupportPoint posX="145" posY="357.5"/>
				<SupportPoint posX="139.417" posY="354.342"/>
				<SupportPoint posX="133.842" posY="350.675"/>
				<SupportPoint posX="128.442" posY="346.783"/>
			</SupportPoints>
		</Transition>
	</Transitions>
</State>

