<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Visitor" uuid="8132E0EB-547E-481E-9975-11D29FDC43E7" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="round" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="leaked" type="::armarx::BoolVariantData" docType="bool" optional="no"/>
		<Parameter name="round" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters>
		<Parameter name="seen" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</LocalParameters>
	<Substates/>
	<Events>
		<Event name="Again"/>
		<Event name="Enough"/>
	</Events>
	<Transitions/>
</State>

