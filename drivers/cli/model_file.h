// A model file in memory for the runtime: read whole, on the 8-byte boundary the runtime
// reads models from, and checked (puppet_model_check). puppet-run's subcommands share it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "puppet/puppet.h"

namespace puppet::drivers::cli {

class ModelFile {
 public:
  // Reads the file; throws formats::FormatError when it cannot be read. The model is not yet
  // judged: status() and info() say what the runtime makes of it.
  explicit ModelFile(const std::string& path);

  const std::string& path() const { return path_; }
  const void* data() const { return words_.data(); }
  std::size_t size() const { return size_; }
  puppet_status status() const { return status_; }
  const puppet_model_info& info() const { return info_; }
  // Throws std::runtime_error "PATH: <the runtime's message>" unless the model is valid.
  void require_valid() const;

 private:
  std::string path_;
  std::vector<std::uint64_t> words_;
  std::size_t size_ = 0;
  puppet_status status_ = PUPPET_OK;
  puppet_model_info info_{};
};

// An instance of a valid model on its own workspace (the host program's memory).
class Character {
 public:
  explicit Character(const ModelFile& model);
  Character(const Character&) = delete;
  Character& operator=(const Character&) = delete;

  puppet_instance* instance() { return instance_; }
  const puppet_instance* instance() const { return instance_; }
  std::uint32_t joints() const { return joints_; }

 private:
  std::vector<std::uint64_t> workspace_;
  puppet_instance* instance_ = nullptr;
  std::uint32_t joints_ = 0;
};

}  // namespace puppet::drivers::cli
