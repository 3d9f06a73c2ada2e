<?xml version="1.0" encoding="utf-8"?>
<Profiles>
        <Profile name="TEO">
                <Package name="WavingReDo" />
                <Profile name="TEOReal" />
        </Profile>
        <Profile name="TEOSimulation" />
</Profiles>
