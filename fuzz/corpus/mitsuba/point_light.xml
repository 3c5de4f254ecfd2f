<?xml version="1.0" encoding="utf-8"?>
<!-- A grey floor, a red sphere at +x (the right of the image: the camera at +z looks down -z)
     and a point light of 10 W/sr. tests/unit/import_mitsuba_render_test.cpp renders it against
     point_light.json, the same scene written by hand in candela's format. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <string name="fov_axis" value="y"/>
        <transform name="to_world">
            <lookat origin="0, 2, 6" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
        </film>
    </sensor>
    <bsdf type="twosided" id="grey">
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.5, 0.5, 0.5"/>
        </bsdf>
    </bsdf>
    <bsdf type="diffuse" id="red">
        <rgb name="reflectance" value="0.8, 0.1, 0.1"/>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <ref id="red"/>
    </shape>
    <emitter type="point">
        <point name="position" x="-1" y="3" z="1"/>
        <rgb name="intensity" value="10, 10, 10"/>
    </emitter>
</scene>
