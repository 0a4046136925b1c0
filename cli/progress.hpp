// Progress on standard error for the command-line tools: one line redrawn in
// place ("\r"), cleared before the report or an error is printed. Shown when
// standard error is a terminal (or when asked); never on standard output.
#pragma once

#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include "mdp/run_control.hpp"

namespace olc::cli {

// One line of standard error, redrawn: each draw overwrites the previous text.
class ProgressLine {
 public:
  void draw(const std::string& text) {
    const std::size_t width = text.size();
    std::cerr << "\r" << text << std::string(width < drawn_ ? drawn_ - width : 0, ' ') << std::flush;
    drawn_ = width;
  }
  // Leaves the line empty, the cursor at its start (nothing if never drawn).
  void clear() {
    if (drawn_ == 0) return;
    std::cerr << "\r" << std::string(drawn_, ' ') << "\r" << std::flush;
    drawn_ = 0;
  }

 private:
  std::size_t drawn_ = 0;
};

// A RunControl sink drawing "tool: stage done/total" on a ProgressLine.
inline RunControl::Sink terminal_progress(const std::string& tool) {
  auto line = std::make_shared<ProgressLine>();
  RunControl::Sink sink;
  sink.update = [tool, line](const std::string& stage, std::uint64_t done, std::uint64_t total) {
    std::string text = tool + ": " + stage;
    if (total > 0)
      text += " " + std::to_string(done) + "/" + std::to_string(total);
    else if (done > 0)
      text += " " + std::to_string(done);
    line->draw(text);
  };
  sink.finished = [line] { line->clear(); };
  return sink;
}

}  // namespace olc::cli
