#include "engine/io/checkpoint.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <unordered_map>

#include "engine/core/errors.hpp"
#include "engine/core/pipeline.hpp"
#include "engine/core/scene.hpp"
#include "engine/core/state_io.hpp"
#include "engine/io/output_files.hpp"

namespace mdsph {

namespace {

constexpr char kMagic[8] = {'M', 'D', 'S', 'P', 'H', 'C', 'K', 'P'};

std::uint64_t fnv1a(std::string_view bytes) {
  return fnv1a64(bytes);
}

template <class T>
void append(std::string& b, const T& v) {
  b.append(reinterpret_cast<const char*>(&v), sizeof v);
}

void persist_identity(StateIO& io, RunIdentity& id) {
  io.set_context("run metadata");
  io("version", id.version);
  io("scene_name", id.scene_name);
  io("scene_hash", id.scene_hash);
  io("params", id.params);
  io("steps", id.steps);
  io("step", id.step);
  io("threads", id.threads);
}

}  // namespace

std::string fnv1a_hex(const std::string& text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return hex;
}

void write_checkpoint(const std::filesystem::path& path, const RunIdentity& id, Scene& scene,
                      Pipeline& pipeline) {
  std::string meta, state;
  RunIdentity copy = id;
  copy.step = scene.step;
  StateIO m = StateIO::saver(meta);
  persist_identity(m, copy);
  StateIO s = StateIO::saver(state);
  scene.persist(s);
  pipeline.persist_state(scene, s);

  std::string file(kMagic, sizeof kMagic);
  append(file, kCheckpointVersion);
  append(file, std::uint64_t(meta.size()));
  file += meta;
  append(file, std::uint64_t(state.size()));
  file += state;
  append(file, fnv1a(file));
  write_file_atomically(path, file, true);
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError("--restart: " + path.string() + " is not a checkpoint file" +
                      (std::filesystem::exists(path, ec) ? "" : " (it does not exist)"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IOError("cannot read " + path.string() + ": " + std::strerror(errno));
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IOError("cannot read " + path.string() + ": " + std::strerror(errno));
  auto invalid = [&](const std::string& why) {
    return ConfigError("--restart: " + path.string() + " is not a valid mdsph checkpoint: " + why);
  };
  const std::size_t head = sizeof kMagic + sizeof(std::uint32_t);
  if (file.size() < head + 3 * sizeof(std::uint64_t) ||
      std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
    throw invalid("it does not start with the checkpoint signature");
  std::uint32_t version = 0;
  std::memcpy(&version, file.data() + sizeof kMagic, sizeof version);
  if (version != kCheckpointVersion)
    throw invalid("format version " + std::to_string(version) + ", this mdsph reads version " +
                  std::to_string(kCheckpointVersion));
  std::uint64_t sum = 0;
  const std::size_t body = file.size() - sizeof sum;
  std::memcpy(&sum, file.data() + body, sizeof sum);
  if (sum != fnv1a(std::string_view(file.data(), body)))
    throw invalid("its checksum does not match (the file is damaged or was cut short)");
  std::size_t pos = head;
  auto section = [&]() {
    std::uint64_t n = 0;
    if (body - pos < sizeof n) throw invalid("a section is cut short");
    std::memcpy(&n, file.data() + pos, sizeof n);
    pos += sizeof n;
    if (body - pos < n) throw invalid("a section is cut short");
    std::string s = file.substr(pos, n);
    pos += n;
    return s;
  };
  Checkpoint c;
  const std::string meta = section();
  StateIO m = StateIO::loader(meta);
  persist_identity(m, c.id);
  c.state = section();
  return c;
}

std::vector<std::string> check_identity(const RunIdentity& saved, const RunIdentity& now) {
  auto mismatch = [](const std::string& what) {
    return ConfigError("--restart: the checkpoint belongs to another run: " + what +
                       "; restart with the scene and --set values of the checkpointed run");
  };
  if (saved.scene_name != now.scene_name)
    throw mismatch("it was taken from scene " + saved.scene_name + ", not " + now.scene_name);
  std::unordered_map<std::string, std::string> mine(now.params.begin(), now.params.end());
  for (const auto& [name, value] : saved.params) {
    auto it = mine.find(name);
    if (it == mine.end()) throw mismatch("parameter '" + name + "' is not declared by the scene");
    if (it->second != value)
      throw mismatch("parameter '" + name + "' was " + value + " at the checkpoint, now " +
                     it->second);
  }
  for (const auto& [name, value] : now.params) {
    bool found = false;
    for (const auto& p : saved.params) found = found || p.first == name;
    if (!found) throw mismatch("parameter '" + name + "' did not exist at the checkpoint");
  }
  if (saved.scene_hash != now.scene_hash)
    throw mismatch("the scene file " + now.scene_name + " changed since the checkpoint");
  std::vector<std::string> warnings;
  if (saved.threads != now.threads)
    warnings.push_back("the checkpointed run used " + std::to_string(saved.threads) +
                       " threads, this one " + std::to_string(now.threads) +
                       ": sums over threads round differently, so the continuation is not "
                       "bit-identical to the uninterrupted run (use --threads " +
                       std::to_string(saved.threads) + ")");
  if (saved.version != now.version)
    warnings.push_back("the checkpoint was written by mdsph " + saved.version + ", this is " +
                       now.version);
  return warnings;
}

void restore_checkpoint(const Checkpoint& c, Scene& scene, Pipeline& pipeline) {
  // The particles' order at setup, to give the engines' setup-time data the checkpoint's order.
  std::unordered_map<std::int64_t, std::int32_t> setup_index;
  const auto& ids = scene.particles.id();
  for (std::size_t i = 0; i < ids.size(); ++i) setup_index[ids[i]] = std::int32_t(i);
  StateIO io = StateIO::loader(c.state);
  scene.persist(io);
  std::vector<std::int32_t> new_index_of_old(ids.size(), -1);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    auto it = setup_index.find(ids[i]);
    if (it == setup_index.end() || new_index_of_old[std::size_t(it->second)] != -1)
      throw ConfigError("the checkpoint does not match this scene: particle id " +
                        std::to_string(ids[i]) + " is not one of the scene's particles");
    new_index_of_old[std::size_t(it->second)] = std::int32_t(i);
  }
  pipeline.restore_state(scene, io, new_index_of_old);
  if (!io.at_end())
    throw ConfigError(
        "the checkpoint does not match this scene: it holds more state than the "
        "scene's engines read back");
}

}  // namespace mdsph
