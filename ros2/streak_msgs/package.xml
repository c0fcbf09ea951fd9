<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- SPDX-License-Identifier: Apache-2.0 -->
<package format="3">
  <name>streak_msgs</name>
  <version>0.1.0</version>
  <description>
    ROS 2 messages of the STREAK pipeline's DDS topics (household object relocation prediction),
    generated from its IDL. With the services' --naming ros2 their topics are ROS 2 topics of
    these types (rt/streak/..., streak_msgs::msg::dds_::Type_).
  </description>
  <maintainer email="maintainers@users.noreply.streak.example">STREAK maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
