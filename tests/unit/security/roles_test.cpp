// SPDX-License-Identifier: Apache-2.0
// Roles by name and from certificate subjects (OU=ROLE), in both forms Fast DDS and openssl print.
#include "streak/dds/roles.hpp"

#include <gtest/gtest.h>

namespace streak::dds {
namespace {

TEST(RolesTest, EveryRoleParsesBackFromItsName) {
  for (const Role role : kRoles) EXPECT_EQ(*parse_role(role_name(role)), role);
  EXPECT_FALSE(parse_role("launch").ok());
}

TEST(RolesTest, RoleOfSubjectReadsTheOrganizationalUnit) {
  EXPECT_EQ(*role_of_subject("/O=STREAK/OU=robot/CN=kitchen-robot"), Role::kRobot);
  EXPECT_EQ(*role_of_subject("CN=train,OU=train,O=STREAK"), Role::kTrain);
  EXPECT_EQ(*role_of_subject("CN=x, OU=graph, O=STREAK"), Role::kGraph);
}

TEST(RolesTest, SubjectWithoutARoleIsRefused) {
  EXPECT_FALSE(role_of_subject("/O=STREAK/CN=train").ok());
  EXPECT_FALSE(role_of_subject("/O=STREAK/OU=trainer/CN=train").ok());
  EXPECT_FALSE(role_of_subject("/O=STREAK/XOU=train/CN=train").ok());
  EXPECT_FALSE(role_of_subject("").ok());
}

TEST(RolesTest, HouseholdsOfSubjectAreItsLocalities) {
  using Names = std::vector<std::string>;
  EXPECT_EQ(households_of_subject("/O=STREAK/OU=robot/L=household0/L=household1/CN=kitchen-robot"),
            (Names{"household0", "household1"}));
  EXPECT_EQ(households_of_subject("CN=kitchen-robot,L=household1,L=household0,OU=robot,O=STREAK"),
            (Names{"household1", "household0"}));
  EXPECT_TRUE(households_of_subject("/O=STREAK/OU=robot/CN=robot").empty());
  EXPECT_TRUE(households_of_subject("/O=STREAK/OU=robot/CN=HALL=x").empty());
}

TEST(RolesTest, RoleSetHoldsExactlyItsRoles) {
  constexpr RoleSet sut{Role::kGraph, Role::kEcho};
  static_assert(sut.contains(Role::kGraph) && sut.contains(Role::kEcho));
  EXPECT_FALSE(sut.contains(Role::kTrain));
  EXPECT_FALSE(RoleSet{}.contains(Role::kGraph));
}

}  // namespace
}  // namespace streak::dds
