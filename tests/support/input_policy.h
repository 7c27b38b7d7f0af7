#pragma once
// For tests whose input files name files by absolute path elsewhere in the repository: lets
// references leave the referring folder while the object lives (input/input_file.h).

#include "sixdof/input/input_file.h"

namespace sixdof::testing {

class AllowOutsidePaths {
 public:
  AllowOutsidePaths() : saved_(CurrentInputPolicy()) {
    InputPolicy p = saved_;
    p.allow_outside_paths = true;
    SetInputPolicy(p);
  }
  ~AllowOutsidePaths() { SetInputPolicy(saved_); }
  AllowOutsidePaths(const AllowOutsidePaths&) = delete;
  AllowOutsidePaths& operator=(const AllowOutsidePaths&) = delete;

 private:
  InputPolicy saved_;
};

}  // namespace sixdof::testing
