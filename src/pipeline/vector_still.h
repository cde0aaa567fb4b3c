#pragma once

#include <optional>
#include <string>

#include "frame/frame.h"
#include "pipeline/description_sink.h"

namespace spp::pipeline {

// One frame as a vector figure (`spp render --still T -o FILE.pdf`, .svg or
// .eps): the description of the frame the PNG still would draw, written as a
// figure is (figure_output.h).
class VectorStillWriter : public DescriptionSink {
 public:
  explicit VectorStillWriter(std::string path) : path_(std::move(path)) {}
  void describe(std::int64_t index, const frame::Frame& frame) override;
  void write(std::int64_t, const std::vector<std::uint8_t>&) override {}
  void finish() override;
  void discard() override {}

 private:
  std::string path_;
  std::optional<frame::Frame> frame_;
};

}  // namespace spp::pipeline
