<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<package format="1" xmlns="https://wiki.freecad.org/Package_Metadata">
  <name>Rational Motion</name>
  <description>Rational kinematics for FreeCAD: rational motions (Juettler's order and class, eq. 22), their trajectories and exact NURBS Bewegflaechen (surfaces swept by a profile under a rational motion), spherical motions and axodes, envelopes of kinematic chains and pole plans of equiform motions. Pure-Python core on numpy.</description>
  <version>0.1.0</version>
  <date>2026-12-13</date>
  <maintainer email="maintainers@users.noreply.github.com">RationalMotion maintainers</maintainer>
  <license file="LICENSE">MIT</license>
  <!-- repository addresses: replace with the published repository -->
  <url type="repository" branch="main">https://github.com/rationalmotion/RationalMotion</url>
  <url type="readme">https://github.com/rationalmotion/RationalMotion/blob/main/README.md</url>
  <icon>icons/RationalMotion.svg</icon>
  <freecadmin>0.20</freecadmin>
  <depend type="python">numpy</depend>
  <tag>kinematics</tag>
  <tag>NURBS</tag>
  <tag>motion</tag>
  <tag>swept surface</tag>

  <content>
    <workbench>
      <name>Rational Motion</name>
      <classname>RationalMotionWorkbench</classname>
      <subdirectory>./</subdirectory>
      <icon>icons/RationalMotion.svg</icon>
      <freecadmin>0.20</freecadmin>
      <depend type="python">numpy</depend>
    </workbench>
  </content>
</package>
