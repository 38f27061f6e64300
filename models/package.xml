<?xml version="1.0"?>
<package format="2">
  <name>drake_curio</name>
  <version>0.1.0</version>
  <description>Robot, prop and scene models of drake_curio (package://drake_curio/...).</description>
  <maintainer email="drake-curio@users.noreply.github.com">drake_curio developers</maintainer>
  <license>BSD-3-Clause</license>
</package>
