#include "profile_json.h"

#include <sstream>

#include "run_folder/text.h"

namespace run_folder::detail {

std::string profile_json(const RunProfile& p, const std::string& indent) {
  std::ostringstream j;
  j << "{\"setup_s\": " << json_number(p.setup_s) << ", \"simulation_s\": " << json_number(p.simulation_s)
    << ", \"rendering_s\": " << json_number(p.rendering_s) << ", \"detection_s\": " << json_number(p.detection_s)
    << ", \"localizers\": {";
  for (std::size_t i = 0; i < p.localizers.size(); ++i)
    j << (i ? "," : "") << "\n" << indent << "  \"" << json_escape(p.localizers[i].name)
      << "\": {\"setup_s\": " << json_number(p.localizers[i].setup_s)
      << ", \"update_s\": " << json_number(p.localizers[i].update_s) << "}";
  j << (p.localizers.empty() ? "}" : "\n" + indent + "}") << ", \"bookkeeping_s\": " << json_number(p.bookkeeping_s)
    << ", \"writing_s\": " << json_number(p.writing_s) << ", \"total_s\": " << json_number(p.total_s) << "}";
  return j.str();
}

RunProfile read_profile(const JsonField& f) {
  f.object();
  RunProfile p;
  p.setup_s = f["setup_s"].number_or_nan();
  p.simulation_s = f["simulation_s"].number_or_nan();
  p.rendering_s = f["rendering_s"].number_or_nan();
  p.detection_s = f["detection_s"].number_or_nan();
  if (f["localizers"].present())
    for (const auto& [name, v] : f["localizers"].object().members) {
      const JsonField l = f["localizers"][name];
      l.object();
      p.localizers.push_back({name, l["setup_s"].number_or_nan(), l["update_s"].number_or_nan()});
    }
  p.bookkeeping_s = f["bookkeeping_s"].number_or_nan();
  p.writing_s = f["writing_s"].number_or_nan();
  p.total_s = f["total_s"].number_or_nan();
  return p;
}

}  // namespace run_folder::detail
