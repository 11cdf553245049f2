// Input files and what a scene can reach (issue 25): a FIFO, a folder or a device named as an
// input is refused without blocking; dofile/loadfile/load_material read .lua files only under
// the allowed folders, compared as canonical paths (.. and symbolic links cannot lead out);
// errors of nested prelude helpers name the scene's line.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "engine/app/batch.hpp"
#include "engine/app/calibration.hpp"
#include "engine/build/builders.hpp"
#include "engine/build/lammps_data.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/input_file.hpp"
#include "lua/scene_script.hpp"
#include "test_util.hpp"

using namespace mdsph;
namespace fs = std::filesystem;

namespace {

// The message of `read`, which must refuse the FIFO `fifo` at once. Timeout-safe: should the
// reader open the FIFO and block, a helper thread opens its write end after 5 s (and closes it,
// so the reader sees the end of the file) and the test fails on the time taken.
std::string fifo_error(const fs::path& fifo, const std::function<void()>& read) {
  std::atomic<bool> done{false};
  std::thread unblock([&] {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!done && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    while (!done) {
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) ::close(fd);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  std::string message = "no ConfigError";
  try {
    read();
  } catch (const ConfigError& e) {
    message = e.message();
  }
  done = true;
  unblock.join();
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(4));
  return message;
}

fs::path make_fifo(const fs::path& dir, const std::string& name) {
  const fs::path p = dir / name;
  REQUIRE(::mkfifo(p.c_str(), 0600) == 0);
  return p;
}

std::string load_error(const std::string& scene, const SceneOptions& options = {}) {
  try {
    (void)load_scene(scene, options);
  } catch (const ConfigError& e) {
    return e.message();
  }
  return "no ConfigError";
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

const char* const kMinimal =
    "box { lo = { 0, 0, 0 }, hi = { 16.24, 16.24, 16.24 } }\n"
    "fcc { a = 4.06, cells = 4, mass = 26.98 }\n"
    "simulation { dt = 0.001, steps = 1 }\n"
    "engines { ForceReset {} }\n";

}  // namespace

TEST_CASE("input files: a FIFO, a folder or a device is refused as such, without blocking") {
  const fs::path dir = test::temp_dir("inputs_fifo");
  CHECK(input_file_kind((dir / "none").string()) == "missing");
  CHECK(input_file_kind(dir.string()) == "a directory");
  CHECK(input_file_kind("/dev/null") == "a character device");
  write(dir / "plain.txt", "x\n");
  CHECK(input_file_kind((dir / "plain.txt").string()).empty());
  CHECK_NOTHROW(require_regular_file((dir / "plain.txt").string(), "the file"));

  const fs::path fifo = make_fifo(dir, "in.fifo");
  CHECK(input_file_kind(fifo.string()) == "a FIFO (named pipe)");
  const std::string is_fifo = "' is a FIFO (named pipe): regular files only";
  Scene s;
  CHECK(fifo_error(fifo, [&] { read_extended_xyz(s, fifo.string(), Kind::MD, {}); }) ==
        "extended-XYZ file '" + fifo.string() + is_fifo + " (give the path of a file)");
  CHECK(fifo_error(fifo, [&] {
          read_lammps_data(s, fifo.string(), {});
        }).find("LAMMPS data file '" + fifo.string() + is_fifo) == 0);
  CHECK(fifo_error(fifo, [&] {
          (void)calibration::read_history(fifo.string());
        }).find("calibrate: the history '" + fifo.string() + is_fifo) == 0);
  CHECK(fifo_error(fifo, [&] {
          (void)batch::read_table(fifo.string());
        }).find("the table '" + fifo.string() + is_fifo) == 0);
  // The scene file itself, and a material file (a FIFO named *.lua in the scene's folder).
  const fs::path scene_fifo = make_fifo(dir, "scene.lua");
  CHECK(fifo_error(scene_fifo, [&] {
          (void)load_scene(scene_fifo.string(), {});
        }).find("the scene file '" + scene_fifo.string() + is_fifo) == 0);
  const fs::path mat_fifo = make_fifo(dir, "material.lua");
  write(dir / "uses_material.lua", "local m = load_material(\"" + mat_fifo.string() + "\")\n");
  const std::string m =
      fifo_error(mat_fifo, [&] { (void)load_scene((dir / "uses_material.lua").string(), {}); });
  CHECK(m.find((dir / "uses_material.lua").string() + ":1: load_material: Lua file '" +
               mat_fifo.string() + is_fifo) == 0);
  // A folder named like a Lua file.
  fs::create_directories(dir / "folder.lua");
  write(dir / "uses_folder.lua", "dofile(\"" + (dir / "folder.lua").string() + "\")\n");
  CHECK(load_error((dir / "uses_folder.lua").string())
            .find(":1: dofile: Lua file '" + (dir / "folder.lua").string() +
                  "' is a directory: regular files only") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("scene sandbox: dofile reaches the allowed folders only, by canonical path") {
  const fs::path base = test::temp_dir("inputs_sandbox");
  const fs::path scene_dir = base / "scene", other = base / "other";
  fs::create_directories(scene_dir / "sub");
  fs::create_directories(other);
  write(other / "helper.lua", "return 7\n");
  write(scene_dir / "sub" / "near.lua", "return 5\n");
  const std::string head = std::string(kMinimal);

  // The scene's own folder (and below it) is allowed.
  write(scene_dir / "ok.lua",
        "assert(dofile(\"" + (scene_dir / "sub" / "near.lua").string() + "\") == 5)\n" + head);
  CHECK_NOTHROW(load_scene((scene_dir / "ok.lua").string(), {}));

  // Another folder: refused, naming the scene's line, the allowed folders and the option.
  const std::string outside = "dofile(\"" + (other / "helper.lua").string() + "\")\n" + head;
  write(scene_dir / "outside.lua", outside);
  std::string m = load_error((scene_dir / "outside.lua").string());
  const std::string canon_scene = fs::weakly_canonical(scene_dir).string();
  CHECK(m.find((scene_dir / "outside.lua").string() + ":1: dofile: '" +
               (other / "helper.lua").string() + "'") == 0);
  CHECK(m.find("is outside the folders a scene may read: " + canon_scene +
               " (the scene's folder)") != std::string::npos);
  CHECK(m.find("give --lua-path DIR to allow another folder (or --trust-scene") !=
        std::string::npos);
  // --lua-path opens that folder; --trust-scene any.
  SceneOptions with_path;
  with_path.lua_paths = {other.string()};
  CHECK_NOTHROW(load_scene((scene_dir / "outside.lua").string(), with_path));
  SceneOptions trusted;
  trusted.trust_scene = true;
  CHECK_NOTHROW(load_scene((scene_dir / "outside.lua").string(), trusted));

  // `..` out of the scene's folder.
  write(scene_dir / "dotdot.lua",
        "dofile(\"" + (scene_dir / "sub" / ".." / ".." / "other" / "helper.lua").string() +
            "\")\n" + head);
  m = load_error((scene_dir / "dotdot.lua").string());
  CHECK(m.find("(" + fs::weakly_canonical(other / "helper.lua").string() +
               ") is outside the folders") != std::string::npos);

  // A symbolic link in the scene's folder to a file outside it, and a linked folder.
  fs::create_symlink(other / "helper.lua", scene_dir / "link.lua");
  fs::create_directory_symlink(other, scene_dir / "linked");
  for (const fs::path& p : {scene_dir / "link.lua", scene_dir / "linked" / "helper.lua"}) {
    write(scene_dir / "symlink.lua", "dofile(\"" + p.string() + "\")\n" + head);
    m = load_error((scene_dir / "symlink.lua").string());
    CHECK(m.find("is outside the folders a scene may read") != std::string::npos);
  }
  // A link to a file that is not a .lua file.
  write(scene_dir / "data.txt", "return 1\n");
  fs::create_symlink(scene_dir / "data.txt", scene_dir / "text.lua");
  write(scene_dir / "to_text.lua",
        "dofile(\"" + (scene_dir / "text.lua").string() + "\")\n" + head);
  CHECK(load_error((scene_dir / "to_text.lua").string()).find("not a .lua file") !=
        std::string::npos);

  // A --lua-path that is not a folder.
  SceneOptions bad;
  bad.lua_paths = {(other / "helper.lua").string()};
  CHECK(load_error((scene_dir / "ok.lua").string(), bad)
            .find("--lua-path '" + (other / "helper.lua").string() + "' is not a folder") == 0);
  fs::remove_all(base);
}

TEST_CASE("scene sandbox: a syntax error of a loaded file, and prelude errors at the caller") {
  const fs::path dir = test::temp_dir("inputs_callers");
  write(dir / "broken.lua", "return {\n");
  write(dir / "uses_broken.lua",
        "local x = 1\ndofile(\"" + (dir / "broken.lua").string() + "\")\n");
  // (Lua shortens the loaded file's name in its syntax message to its last 60 characters.)
  std::string m = load_error((dir / "uses_broken.lua").string());
  CHECK(m.find((dir / "uses_broken.lua").string() + ":2: dofile: ") == 0);
  CHECK(m.find("broken.lua:2:") != std::string::npos);
  // loadfile returns nil and the message for a syntax error (as Lua's does).
  write(dir / "loadfile.lua", "local f, err = loadfile(\"" + (dir / "broken.lua").string() +
                                  "\")\nassert(f == nil)\nerror(err, 0)\n");
  m = load_error((dir / "loadfile.lua").string());
  CHECK(m.find((dir / "loadfile.lua").string() + ":1: loadfile: ") == 0);
  CHECK(m.find("broken.lua:2:") != std::string::npos);
  // A helper file the scene loads calls a prelude helper, which calls another: the error names
  // the helper file's line (the first frame outside the prelude), not the prelude's.
  write(
      dir / "solid.lua",
      "local x = 1\nlocal f = md_sph_column_forces(\"total\", \"not a material\", {})\nreturn f\n");
  write(dir / "uses_solid.lua", "local f = dofile(\"" + (dir / "solid.lua").string() + "\")\n");
  m = load_error((dir / "uses_solid.lua").string());
  CHECK(m.find((dir / "solid.lua").string() + ":2: sph_solid: material must be a material table") ==
        0);
  CHECK(m.find("prelude") == std::string::npos);
  fs::remove_all(dir);
}
