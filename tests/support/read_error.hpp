// The InputError the reader raises on a text (a test failure when it raises
// none), for suites that check the reader's messages.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "mdp/json_io.hpp"

namespace olc::test {

inline InputError read_error(const std::string& text, const ReadOptions& options = {}) {
  try {
    read_instance_string(text, options);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", "");
}

}  // namespace olc::test
