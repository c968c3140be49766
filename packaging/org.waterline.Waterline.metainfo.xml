<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.waterline.Waterline</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Waterline</name>
  <summary>Inspection workbench for partially submerged marine structures</summary>
  <summary xml:lang="de">Inspektionswerkzeug für teilweise getauchte maritime Bauwerke</summary>
  <description>
    <p>
      Waterline rebuilds 3-D models of jetties, floating platforms and boats from LiDAR
      scans above the waterline and side-looking multibeam sonar below it, with scan
      registration (ICP) as the only navigation.
    </p>
    <ul>
      <li>Browse scan sequences coloured by height or intensity</li>
      <li>Reconstruct trajectories, merged maps and dense clouds</li>
      <li>Occupancy grids and meshes for inspection reports</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.waterline.Waterline.desktop</launchable>
  <screenshots>
    <screenshot type="default">
      <caption>A real scan coloured by height</caption>
      <image>https://example.invalid/waterline/docs/images/waterline-real-scan.png</image>
    </screenshot>
  </screenshots>
  <provides>
    <binary>waterline</binary>
    <binary>waterline-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-14"/>
  </releases>
</component>
