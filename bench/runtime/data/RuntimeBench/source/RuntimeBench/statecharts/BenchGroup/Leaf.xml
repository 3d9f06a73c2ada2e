<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Leaf" uuid="5FA5C4D9-BB71-4895-86C5-6AFFBBCBB952" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="a" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="b" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="c" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="d" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Go"/>
	</Events>
	<Transitions/>
</State>

