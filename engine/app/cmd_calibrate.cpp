// `mdsph calibrate HISTORY.csv`: the J2 material fitted to a tension history, as Table 1 and,
// with --material, as a Lua file for scenes. The fit is in engine/app/calibration.cpp.
#include <fstream>
#include <ostream>

#include <boost/program_options.hpp>

#include "engine/app/calibration.hpp"
#include "engine/app/commands.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/output_files.hpp"

namespace po = boost::program_options;

namespace mdsph {

int calibrate_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  po::options_description opts("calibrate options");
  opts.add_options()("help,h", "show this help")(
      "mode", po::value<std::string>()->default_value("uniaxial_strain"),
      "the test the curve comes from: uniaxial_strain (lateral box fixed) or uniaxial_stress")(
      "hardening", po::value<std::string>()->default_value("swift"), "swift, ludwik or linear")(
      "convention", po::value<std::string>()->default_value("paper"),
      "paper (Table 1's reading: E = secant sigma_yy/eps, sigma_y = sigma_yy at yield) or "
      "consistent (the 3D J2 material that reproduces a uniaxial-strain curve)")(
      "max-strain", po::value<double>()->default_value(0.2), "last strain of the hardening fit")(
      "material", po::value<std::string>(), "write the fitted material as a Lua file")(
      "prefix", po::value<std::string>()->default_value("box"),
      "stress columns PREFIX_yy, PREFIX_xx, PREFIX_zz (GPa)");
  po::options_description hidden;
  hidden.add_options()("command", po::value<std::string>())("history", po::value<std::string>());
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("command", 1).add("history", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    err << "mdsph calibrate: " << e.what() << "\n" << kUsage;
    return kExitBadInput;
  }
  if (vm.count("help")) {
    out << kUsage << "\n" << opts;
    return kExitOk;
  }
  if (!vm.count("history")) {
    err << "mdsph calibrate: missing HISTORY.csv (e.g. out/tension_md/history.csv)\n" << kUsage;
    return kExitBadInput;
  }
  const std::string path = vm["history"].as<std::string>();
  calibration::Options o;
  o.mode = vm["mode"].as<std::string>();
  o.hardening = vm["hardening"].as<std::string>();
  o.convention = vm["convention"].as<std::string>();
  o.max_strain = vm["max-strain"].as<double>();
  const calibration::Fit f =
      calibration::fit(calibration::read_history(path, vm["prefix"].as<std::string>()), o);
  out << calibration::table(f);
  if (vm.count("material")) {
    const std::string file = vm["material"].as<std::string>();
    write_file_atomically(file, calibration::material_lua(f, path));  // IOError on failure
    out << "material written to " << file << "\n";
  }
  return kExitOk;
}

}  // namespace mdsph
