<?xml version="1.0" encoding="utf-8"?>
<!-- Benedikt Bitterli's "Cornell Box" (benedikt-bitterli.me/resources), CC0 1.0: see
     LICENSE.txt. Written by make_cornell_xml.py from cornell_geometry.json. -->
<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="65"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="19.5"/>
        <transform name="to_world"><lookat origin="0, 1, 6.8" target="0, 1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
        <film type="hdrfilm"><integer name="width" value="1024"/><integer name="height" value="1024"/></film>
    </sensor>
    <bsdf type="twosided" id="LeftWall"><bsdf type="diffuse">
        <rgb name="reflectance" value="0.63, 0.065, 0.05"/></bsdf></bsdf>
    <bsdf type="twosided" id="RightWall"><bsdf type="diffuse">
        <rgb name="reflectance" value="0.14, 0.45, 0.091"/></bsdf></bsdf>
    <bsdf type="twosided" id="Floor"><bsdf type="diffuse">
        <rgb name="reflectance" value="0.725, 0.71, 0.68"/></bsdf></bsdf>
    <bsdf type="twosided" id="Ceiling"><bsdf type="diffuse">
        <rgb name="reflectance" value="0.725, 0.71, 0.68"/></bsdf></bsdf>
    <bsdf type="twosided" id="BackWall"><bsdf type="diffuse">
        <rgb name="reflectance" value="0.725, 0.71, 0.68"/></bsdf></bsdf>
    <bsdf type="twosided" id="ShortBox"><bsdf type="diffuse">
        <rgb name="reflectance" value="0.725, 0.71, 0.68"/></bsdf></bsdf>
    <bsdf type="twosided" id="TallBox"><bsdf type="diffuse">
        <rgb name="reflectance" value="0.725, 0.71, 0.68"/></bsdf></bsdf>
    <shape type="rectangle">
        <transform name="to_world"><matrix value="0 1 2e-07 0 0 -2e-07 1 0 1 0 -0 0 0 0 0 1"/></transform>
        <ref id="Floor"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><matrix value="-1 0 -0 0 0 0 -1 2 0 -1 -0 0 0 0 0 1"/></transform>
        <ref id="Ceiling"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><matrix value="0 1 0 0 1 0 0 1 0 0 -1 -1 0 0 0 1"/></transform>
        <ref id="BackWall"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><matrix value="0 0 1 1 1 0 0 1 0 1 0 0 0 0 0 1"/></transform>
        <ref id="RightWall"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><matrix value="0 0 -1 -1 1 0 0 1 0 -1 0 0 0 0 0 1"/></transform>
        <ref id="LeftWall"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><matrix value="0 0.08516405 0.28954205 0.328631 -0.3 0 0 0.3 0 -0.2849512 0.086536 0.3745918 0 0 0 1"/></transform>
        <ref id="ShortBox"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><matrix value="0 0.286776 0.098229 -0.335439 -0.6 0 0 0.6 0 -0.0997985 0.2822656 -0.2914149 0 0 0 1"/></transform>
        <ref id="TallBox"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><matrix value="0.235 0 0 -0.005 0 0 -1 1.98 0 0.19 0 -0.03 0 0 0 1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="17, 12, 4"/></emitter>
    </shape>
</scene>
