<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Compare" uuid="5CC0A17E-0000-4000-8000-000000000003" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="a" type="::armarx::DoubleVariantData" docType="double" optional="no"/>
		<Parameter name="b" type="::armarx::DoubleVariantData" docType="double" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Equal">
			<Description>a == b</Description>
		</Event>
		<Event name="Greater">
			<Description>a &gt; b</Description>
		</Event>
		<Event name="Less">
			<Description>a &lt; b</Description>
		</Event>
	</Events>
	<Transitions/>
</State>

