// A fresh output folder per test under the system temp folder.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

inline std::string freshDir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("shadelab_artefacts_" + std::string(info->name()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}
