<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE State SYSTEM "http://10.255.255.1/state.dtd" [
 <!ENTITY remote SYSTEM "http://10.255.255.1/secret">
]>
<State version="1.2" name="A" uuid="BAD1A2B3-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<Events>
		<Event name="&remote;"/>
	</Events>
</State>
