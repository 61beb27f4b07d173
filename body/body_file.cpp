#include "body/body_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "body/json_locator.hpp"

namespace labansim::body {
namespace {

using nlohmann::json;

std::string type_name(const json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string " + v.dump();
  if (v.is_boolean()) return v.dump();
  if (v.is_null()) return "null";
  if (v.is_array()) return "an array";
  return "an object";
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& file)
      : text_(text), file_(file), where_(locate_json(text)) {}

  Diagnostics diags;
  BodyOverrides out;

  void error(const std::string& pointer, std::string message, std::string expected,
             std::string found, bool at_key = false) {
    Diagnostic d;
    d.file = file_;
    d.path = pointer.empty() ? "/" : pointer;
    d.message = std::move(message);
    d.expected = std::move(expected);
    d.found = std::move(found);
    // The key's place when asked for and known, else the value's (each table searched with its
    // own iterators).
    const auto key = at_key ? where_.key.find(pointer) : where_.key.end();
    if (key != where_.key.end()) {
      d.position = position_of_offset(text_, key->second);
    } else if (const auto value = where_.value.find(pointer); value != where_.value.end()) {
      d.position = position_of_offset(text_, value->second);
    }
    diags.add(std::move(d));
  }

  // Checks that `obj` has only `allowed` members.
  void only(const json& obj, const std::string& pointer,
            std::initializer_list<const char*> allowed) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      std::string list;
      for (const char* a : allowed) {
        ok |= it.key() == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!ok)
        error(pointer + "/" + it.key(), "unknown field '" + it.key() + "'", "one of " + list,
              "'" + it.key() + "'", true);
    }
  }

  std::optional<double> number(const json& obj, const std::string& pointer, const char* key,
                               double lo, double hi, const std::string& what) {
    if (!obj.contains(key)) return std::nullopt;
    const json& v = obj[key];
    const std::string p = pointer + "/" + key;
    if (!v.is_number()) {
      error(p, std::string("'") + key + "' must be a number", what, type_name(v));
      return std::nullopt;
    }
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi)) {
      std::ostringstream found;
      found << x;
      error(p, std::string("'") + key + "' is out of range", what, found.str());
      return std::nullopt;
    }
    return x;
  }

  double required(const json& obj, const std::string& pointer, const char* key, double lo,
                  double hi, const std::string& what) {
    if (!obj.contains(key)) {
      error(pointer, std::string("missing field '") + key + "'", what, "nothing");
      return 0;
    }
    return number(obj, pointer, key, lo, hi, what).value_or(0);
  }

  bool object(const json& v, const std::string& pointer, const std::string& what) {
    if (v.is_object()) return true;
    error(pointer, what + " must be an object", "an object", type_name(v));
    return false;
  }

  void segment(SegmentName s, const json& v, const std::string& p) {
    if (!object(v, p, "a segment entry")) return;
    only(v, p, {"distance", "mass", "centroid", "twist", "stop"});
    SegmentOverride o;
    o.distance = number(v, p, "distance", 1e-4, 3.0, "a length in metres, 0.0001 to 3");
    o.mass = number(v, p, "mass", 0.0, 500.0, "a mass in kilograms, 0 to 500");
    o.centroid = number(v, p, "centroid", 0.0, 1.0, "a fraction of the segment, 0 to 1");
    if (v.contains("twist") && object(v["twist"], p + "/twist", "'twist'")) {
      const json& t = v["twist"];
      only(t, p + "/twist", {"positive_limit", "negative_limit"});
      o.twist_positive = number(t, p + "/twist", "positive_limit", 0, 180, "degrees, 0 to 180");
      o.twist_negative = number(t, p + "/twist", "negative_limit", -180, 0, "degrees, -180 to 0");
    }
    if (v.contains("stop") && object(v["stop"], p + "/stop", "'stop'"))
      stop(v["stop"], p + "/stop", o);
    out.segments[s] = o;
  }

  void stop(const json& v, const std::string& p, SegmentOverride& o) {
    only(v, p, {"kind", "plus_x", "minus_x", "plus_y", "minus_y", "flexion"});
    StopOverride st;
    const std::string kinds = "\"free\", \"ball\", \"hinge\" or \"rigid\"";
    if (!v.contains("kind")) {
      error(p, "missing field 'kind'", kinds, "nothing");
      return;
    }
    const json& k = v["kind"];
    const std::string ks = k.is_string() ? k.get<std::string>() : "";
    if (ks == "free")
      st.kind = StopKind::free;
    else if (ks == "ball")
      st.kind = StopKind::ball;
    else if (ks == "hinge")
      st.kind = StopKind::hinge;
    else if (ks == "rigid")
      st.kind = StopKind::rigid;
    else {
      error(p + "/kind", "unknown stop kind", kinds, type_name(k));
      return;
    }
    const std::string deg = "degrees, 0 to 180";
    if (st.kind == StopKind::ball) {
      st.plus_x = required(v, p, "plus_x", 0, 180, deg);
      st.minus_x = required(v, p, "minus_x", 0, 180, deg);
      st.plus_y = required(v, p, "plus_y", 0, 180, deg);
      st.minus_y = required(v, p, "minus_y", 0, 180, deg);
    } else if (st.kind == StopKind::hinge) {
      st.flexion = required(v, p, "flexion", 0, 180, deg);
    }
    o.stop = st;
  }

  void joint(JointName j, const json& v, const std::string& p) {
    if (!object(v, p, "a joint entry")) return;
    only(v, p, {"forbidden"});
    if (!v.contains("forbidden")) return;
    const json& f = v["forbidden"];
    const std::string fp = p + "/forbidden";
    if (!f.is_array()) {
      error(fp, "'forbidden' must be an array of directions", "an array of [x, y, z]",
            type_name(f));
      return;
    }
    std::vector<Vec3> dirs;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const json& d = f[i];
      const std::string dp = fp + "/" + std::to_string(i);
      if (!d.is_array() || d.size() != 3 || !d[0].is_number() || !d[1].is_number() ||
          !d[2].is_number()) {
        error(dp, "a direction must be three numbers", "[x, y, z]", type_name(d));
        continue;
      }
      const Vec3 v3(d[0].get<double>(), d[1].get<double>(), d[2].get<double>());
      if (glm::length(v3) < 1e-9) {
        error(dp, "a direction must not be the zero vector", "a non-zero [x, y, z]", "[0, 0, 0]");
        continue;
      }
      dirs.push_back(glm::normalize(v3));
    }
    out.joints[j].forbidden = dirs;
  }

  void document(const json& doc) {
    if (!object(doc, "", "a body file")) return;
    only(doc, "", {"labansim_body", "height", "mass", "segments", "joints"});
    if (!doc.contains("labansim_body")) {
      error("", "missing field 'labansim_body'", "\"labansim_body\": 1", "nothing");
    } else if (!doc["labansim_body"].is_number_integer() || doc["labansim_body"].get<int>() != 1) {
      error("/labansim_body", "unsupported body file version", "1", doc["labansim_body"].dump());
    }
    out.height = number(doc, "", "height", 0.3, 3.0, "a height in metres, 0.3 to 3")
                     .value_or(kDefaultHeight);
    out.mass =
        number(doc, "", "mass", 1.0, 500.0, "a mass in kilograms, 1 to 500").value_or(kDefaultMass);
    if (doc.contains("segments") && object(doc["segments"], "/segments", "'segments'")) {
      for (auto it = doc["segments"].begin(); it != doc["segments"].end(); ++it) {
        const std::string p = "/segments/" + it.key();
        const auto s = segment_from_name(it.key());
        if (!s || index(*s) >= kBodySegmentCount) {
          error(p, "unknown segment '" + it.key() + "'", "a segment name such as left_upper_arm",
                "'" + it.key() + "'", true);
          continue;
        }
        segment(*s, it.value(), p);
      }
    }
    if (doc.contains("joints") && object(doc["joints"], "/joints", "'joints'")) {
      for (auto it = doc["joints"].begin(); it != doc["joints"].end(); ++it) {
        const std::string p = "/joints/" + it.key();
        const auto j = joint_from_name(it.key());
        if (!j || index(*j) >= kBodyJointCount) {
          error(p, "unknown joint '" + it.key() + "'", "a joint name such as left_ankle",
                "'" + it.key() + "'", true);
          continue;
        }
        joint(*j, it.value(), p);
      }
    }
  }

 private:
  std::string_view text_;
  std::string file_;
  JsonLocations where_;
};

// nlohmann's message, "... syntax error while parsing value - invalid number; expected digit
// after '.'; last read: '0..'", as our parts: what is wrong, what was expected, what was found.
void describe_syntax_error(const std::string& what, Diagnostic& x) {
  x.message = "not valid JSON";
  x.expected = "a JSON value (an object, array, string, number, true, false or null)";
  const auto dash = what.find(" - ");
  if (dash == std::string::npos) {
    x.found = what;
    return;
  }
  std::string rest = what.substr(dash + 3);
  while (!rest.empty()) {
    const auto semi = rest.find("; ");
    const std::string part = rest.substr(0, semi);
    rest = semi == std::string::npos ? "" : rest.substr(semi + 2);
    if (part.rfind("expected ", 0) == 0) {
      x.expected = part.substr(9);
    } else if (part.rfind("last read: ", 0) == 0) {
      x.found = part.substr(11);
    } else if (part.rfind("unexpected ", 0) == 0) {
      if (x.found.empty()) x.found = part.substr(11);
    } else {
      x.message += ": " + part;  // "invalid number", "invalid literal", ...
    }
  }
  if (x.found.empty()) x.found = "something else";
}

}  // namespace

Result<BodyOverrides> parse_body_file(std::string_view text, const std::string& file) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    Diagnostics d;
    Diagnostic x;
    x.file = file;
    x.position = position_of_offset(text, e.byte > 0 ? e.byte - 1 : 0);
    describe_syntax_error(e.what(), x);
    d.add(std::move(x));
    return failure(std::move(d));
  }
  Reader r(text, file);
  r.document(doc);
  if (!r.diags.empty()) return failure(std::move(r.diags));
  return r.out;
}

Result<BodyOverrides> read_body_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Diagnostics d;
    d.add({path, {}, "cannot read the body file", "a readable JSON file", "no such file", ""});
    return failure(std::move(d));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_body_file(ss.str(), path);
}

}  // namespace labansim::body
