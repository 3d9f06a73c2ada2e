<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Summarize" uuid="D1DEC1C5-546C-4858-B575-B19F0C1C16C3" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="values" type="::armarx::SingleTypeVariantListBase(::armarx::FloatVariantData)" docType="List(float)" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="maximum" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="mean value" type="::armarx::FloatVariantData" docType="float" optional="no"/>
		<Parameter name="summary" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done">
			<Description>The outputs hold the statistics of the values</Description>
		</Event>
		<Event name="Empty">
			<Description>There were no values</Description>
		</Event>
	</Events>
	<Transitions/>
</State>

