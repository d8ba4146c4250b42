// cli/repro/templates.cpp — the library calls of the reproduction programs (templates.hpp).
//
// Each template is the adapter's member (properties/backends/<lib>.hpp, cited) with orient's types
// replaced by the program's plain arrays. Only the capabilities that appear in the conformance
// findings, and a few cheap neighbours, have one; everything else is nullopt with a reason.
#include "templates.hpp"

#include <cctype>
#include <map>
#include <utility>

namespace orientcheck::cli::repro {
namespace {

/// "euler.from_quat[intrinsic zyx]" → ("euler.from_quat", "intrinsic zyx").
std::pair<std::string, std::string> split_capability(const std::string& capability) {
  const std::size_t open = capability.find('[');
  if (open == std::string::npos || capability.back() != ']') return {capability, ""};
  return {capability.substr(0, open), capability.substr(open + 1, capability.size() - open - 2)};
}

struct Sequence {
  bool intrinsic = true;
  std::string axes;  // "zyx"
};
std::optional<Sequence> parse_sequence(const std::string& s) {
  Sequence q;
  std::string rest;
  if (s.rfind("intrinsic ", 0) == 0) {
    q.intrinsic = true;
    rest = s.substr(10);
  } else if (s.rfind("extrinsic ", 0) == 0) {
    q.intrinsic = false;
    rest = s.substr(10);
  } else {
    return std::nullopt;
  }
  if (rest.size() != 3) return std::nullopt;
  for (char c : rest)
    if (c != 'x' && c != 'y' && c != 'z') return std::nullopt;
  if (rest[0] == rest[1] || rest[1] == rest[2]) return std::nullopt;
  q.axes = rest;
  return q;
}
std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
int axis_index(char c) { return c - 'x'; }

// The loops that copy a 3x3 matrix between the program's m[row][column] and a library's type.
const std::string for_ij = "for (int i = 0; i < 3; ++i)\n    for (int j = 0; j < 3; ++j) ";

Call make(std::string preamble, std::string function, std::string code, std::string why = "") {
  Call c;
  c.preamble = std::move(preamble);
  c.function = std::move(function);
  c.code = std::move(code);
  c.why = std::move(why);
  return c;
}

/// What an Euler getter's angles mean, for the comment: "Rz(yaw) Ry(pitch) Rx(roll)".
std::string euler_meaning(const Sequence& s, const std::string& a0, const std::string& a1, const std::string& a2) {
  const std::string n[3] = {a0, a1, a2};
  std::string out;
  for (int k = 0; k < 3; ++k) {
    const int i = s.intrinsic ? k : 2 - k;  // intrinsic: R = Ra(e0) Rb(e1) Rc(e2); extrinsic: Rc(e2) Rb(e1) Ra(e0)
    out += std::string(out.empty() ? "" : " ") + "R" + s.axes[static_cast<std::size_t>(i)] + "(" +
           n[static_cast<std::size_t>(i)] + ")";
  }
  return out;
}
std::string euler_why(const Sequence& s, const std::string& a0, const std::string& a1, const std::string& a2) {
  return "// Expected: angles whose rotation " + euler_meaning(s, a0, a1, a2) +
         " (the library's own convention)\n// is q's rotation, outer angles in (-pi, pi], the middle one in " +
         (s.axes[0] == s.axes[2] ? "[0, pi]" : "[-pi/2, pi/2]") + ".\n";
}

// ---- glm 0.9.9.8 (properties/backends/glm.hpp) ----------------------------------------------
std::optional<Call> glm(const std::string& cap, const std::string& arg, const std::string& functions,
                        std::string& why_not) {
  const std::string pre = "#define GLM_ENABLE_EXPERIMENTAL  // for the gtx headers\n#include <glm/glm.hpp>\n"
                          "#include <glm/gtc/quaternion.hpp>\n#include <glm/gtx/quaternion.hpp>\n";
  const std::string Q = "glm::qua<T>(q[0], q[1], q[2], q[3])";  // qua(w, x, y, z): detail/type_quat.hpp:91
  const std::string out4 = "  const T r[4] = {g.w, g.x, g.y, g.z};\n";
  if (cap == "inverse")
    return make(pre, "glm::inverse(qua)", "  const glm::qua<T> g = glm::inverse(" + Q + ");  // qua(w, x, y, z)\n" + out4);
  if (cap == "conjugate")
    return make(pre, "glm::conjugate(qua)", "  const glm::qua<T> g = glm::conjugate(" + Q + ");  // qua(w, x, y, z)\n" + out4);
  if (cap == "normalize")
    return make(pre, "glm::normalize(qua)", "  const glm::qua<T> g = glm::normalize(" + Q + ");  // qua(w, x, y, z)\n" + out4);
  if (cap == "to_axis_angle")
    return make(pre, "glm::axis(qua), glm::angle(qua)",
                "  const glm::qua<T> g(q[0], q[1], q[2], q[3]);  // qua(w, x, y, z)\n"
                "  const glm::vec<3, T> ga = glm::axis(g);\n"
                "  const T axis[3] = {ga.x, ga.y, ga.z};\n"
                "  const T angle = glm::angle(g);\n");
  if (cap == "to_rotation_vector")
    return make(pre, "glm::log(qua), times 2",
                "  const glm::qua<T> g = glm::log(" + Q + ");  // qua(w, x, y, z)\n"
                "  const T r[3] = {T(2) * g.x, T(2) * g.y, T(2) * g.z};  // the rotation vector is 2 log(q)\n");
  if (cap == "from_rotation_vector")
    return make(pre, "glm::exp(qua) of (0, v/2)",
                "  const glm::qua<T> g = glm::exp(glm::qua<T>(T(0), v[0] / T(2), v[1] / T(2), v[2] / T(2)));\n" + out4);
  if (cap == "to_matrix")
    return make(pre, "glm::mat3_cast(qua)",
                "  const glm::mat<3, 3, T> g = glm::mat3_cast(" + Q + ");  // qua(w, x, y, z)\n"
                "  T r[3][3];\n  " + for_ij + "r[i][j] = g[j][i];  // glm is column-major: g[column][row]\n");
  if (cap == "from_matrix")
    return make(pre, "glm::quat_cast(mat3)",
                "  glm::mat<3, 3, T> gm(T(1));\n  " + std::string(for_ij) +
                    "gm[j][i] = m[i][j];  // glm is column-major: gm[column][row]\n"
                    "  const glm::qua<T> g = glm::quat_cast(gm);\n" + out4);
  if (cap == "orthonormalize")
    return make(pre + "#include <glm/gtx/orthonormalize.hpp>\n", "glm::orthonormalize(mat3)",
                "  glm::mat<3, 3, T> gm(T(1));\n  " + std::string(for_ij) +
                    "gm[j][i] = m[i][j];  // glm is column-major: gm[column][row]\n"
                    "  const glm::mat<3, 3, T> g = glm::orthonormalize(gm);\n"
                    "  T r[3][3];\n  " + for_ij + "r[i][j] = g[j][i];\n");
  if (cap == "rotation_between") {
    Call c = make(pre, "glm::rotation(vec3, vec3)",
                  "  const glm::qua<T> g = glm::rotation(glm::vec<3, T>(a[0], a[1], a[2]), glm::vec<3, T>(b[0], b[1], b[2]));\n" +
                      out4);
    c.normalized_vectors = true;  // gtx/quaternion.inl:122 assumes unit vectors
    return c;
  }
  if (cap == "interpolate") {
    const std::map<std::string, std::pair<std::string, std::string>> methods{
        {"slerp", {"glm::slerp", "// Expected: slerp along the short arc (glm::slerp negates q when p.q < 0): the unit quaternion\n"
                                 "// a fraction t of the way from p to q' = +-q at constant angular velocity.\n"}},
        {"mix", {"glm::mix", "// Expected: slerp along the given sign (glm::mix does not flip q): the unit quaternion a\n"
                             "// fraction t of the way along the 4D great arc from p to q, at constant angular velocity.\n"}},
        {"lerp", {"glm::lerp", "// Expected: the linear blend (1 - t) p + t q (glm::lerp neither normalizes nor flips signs).\n"}}};
    const auto it = methods.find(arg);
    if (it == methods.end()) {
      why_not = "glm has no interpolator '" + arg + "'";
      return std::nullopt;
    }
    return make(pre, it->second.first + "(qua, qua, T)",
                "  const glm::qua<T> g = " + it->second.first +
                    "(glm::qua<T>(p[0], p[1], p[2], p[3]), glm::qua<T>(q[0], q[1], q[2], q[3]), t);  // qua(w, x, y, z)\n" + out4,
                it->second.second);
  }
  if (cap == "euler.from_quat") {
    const auto s = parse_sequence(arg);
    if (s && !s->intrinsic && s->axes == "xyz" && starts_with(functions, "glm::qua(vec3 eulerAngle)"))
      return make(pre, "glm::eulerAngles(qua)",
                  "  const glm::vec<3, T> e = glm::eulerAngles(" + Q + ");  // (pitch, yaw, roll); qua(w, x, y, z)\n"
                  "  const T r[3] = {e.x, e.y, e.z};\n",
                  euler_why(*s, "pitch", "yaw", "roll"));
    const std::string tag = "glm::extractEulerAngle";
    const std::size_t at = functions.rfind(tag);
    if (s && s->intrinsic && at != std::string::npos && functions.substr(at + tag.size()) == upper(s->axes)) {
      const std::string abc = upper(s->axes);
      return make(pre + "#include <glm/gtx/euler_angles.hpp>\n", "glm::mat4_cast(qua) + glm::extractEulerAngle" + abc,
                  "  T t1 = 0, t2 = 0, t3 = 0;\n"
                  "  glm::extractEulerAngle" + abc + "(glm::mat4_cast(" + Q + "), t1, t2, t3);  // qua(w, x, y, z)\n"
                  "  const T r[3] = {t1, t2, t3};\n",
                  euler_why(*s, "t1", "t2", "t3"));
    }
    why_not = "no glm Euler template for " + arg + " (" + functions + ")";
    return std::nullopt;
  }
  why_not = "no glm template for " + cap;
  return std::nullopt;
}

// ---- cglm 0.8.8, float (properties/backends/cglm.hpp) ----------------------------------------
std::optional<Call> cglm(const std::string& cap, const std::string& arg, const std::string& functions,
                         std::string& why_not) {
  const std::string pre = "#include <cglm/cglm.h>\n";
  // cglm stores [x, y, z, w] (quat.h:75-83); glm_quat_init(q, x, y, z, w) (quat.h:130).
  const std::string in_q = "  versor cq;\n  glm_quat_init(cq, q[1], q[2], q[3], q[0]);  // cglm stores [x, y, z, w]\n";
  const std::string out4 = "  const T r[4] = {cr[3], cr[0], cr[1], cr[2]};  // back to (w, x, y, z)\n";
  if (cap == "inverse") return make(pre, "glm_quat_inv", in_q + "  versor cr;\n  glm_quat_inv(cq, cr);\n" + out4);
  if (cap == "conjugate") return make(pre, "glm_quat_conjugate", in_q + "  versor cr;\n  glm_quat_conjugate(cq, cr);\n" + out4);
  if (cap == "normalize")
    return make(pre, "glm_quat_normalize_to", in_q + "  versor cr;\n  glm_quat_normalize_to(cq, cr);\n" + out4);
  if (cap == "to_axis_angle")
    return make(pre, "glm_quat_axis, glm_quat_angle", in_q + "  vec3 axis;\n  glm_quat_axis(cq, axis);\n  const T angle = glm_quat_angle(cq);\n");
  if (cap == "from_matrix")
    return make(pre, "glm_mat3_quat",
                "  mat3 cm;\n  " + std::string(for_ij) + "cm[j][i] = m[i][j];  // cglm is column-major: cm[column][row]\n"
                "  versor cr;\n  glm_mat3_quat(cm, cr);\n" + out4);
  if (cap == "rotation_between") {
    Call c = make(pre, "glm_quat_from_vecs",
                  "  vec3 ca = {a[0], a[1], a[2]}, cb = {b[0], b[1], b[2]};\n  versor cr;\n  glm_quat_from_vecs(ca, cb, cr);\n" + out4);
    c.normalized_vectors = true;  // quat.h:193-194 requires unit vectors
    return c;
  }
  if (cap == "interpolate") {
    const std::map<std::string, std::string> why{
        {"slerp", "// Expected: slerp along the short arc (glm_quat_slerp negates p when p.q < 0): the unit\n"
                  "// quaternion a fraction t of the way from p to q at constant angular velocity.\n"},
        {"nlerp", "// Expected: normalize((1 - t) p + t q'), q' = +-q on p's side (glm_quat_nlerp's own formula, exactly).\n"},
        {"lerp", "// Expected: the linear blend (1 - t) p + t q (not normalized, no sign flip).\n"},
        {"lerpc", "// Expected: the linear blend (1 - t) p + t q (t clamped to [0, 1]; not normalized, no sign flip).\n"}};
    const auto it = why.find(arg);
    if (it == why.end()) {
      why_not = "cglm has no interpolator '" + arg + "'";
      return std::nullopt;
    }
    return make(pre, "glm_quat_" + arg,
                "  versor cp, cq, cr;\n  glm_quat_init(cp, p[1], p[2], p[3], p[0]);  // cglm stores [x, y, z, w]\n"
                "  glm_quat_init(cq, q[1], q[2], q[3], q[0]);\n  glm_quat_" + arg + "(cp, cq, t, cr);\n" + out4,
                it->second);
  }
  if (cap == "euler.from_quat") {
    const auto s = parse_sequence(arg);
    if (s && s->intrinsic && s->axes == "xyz" && contains(functions, "glm_euler_angles"))
      return make(pre, "glm_quat_mat4 + glm_euler_angles",
                  in_q + "  mat4 cm;\n  glm_quat_mat4(cq, cm);\n  vec3 d;\n  glm_euler_angles(cm, d);  // [X, Y, Z] angles\n"
                         "  const T r[3] = {d[0], d[1], d[2]};\n",
                  euler_why(*s, "d[0]", "d[1]", "d[2]"));
    why_not = "cglm has no Euler extractor for " + arg;
    return std::nullopt;
  }
  why_not = "no cglm template for " + cap;
  return std::nullopt;
}

// ---- Bullet 3.24 LinearMath (properties/backends/bullet.hpp) ---------------------------------
std::optional<Call> bullet(const std::string& cap, const std::string& arg, const std::string& functions,
                           const std::string& precision, std::string& why_not) {
  std::string pre = precision == "double" ? "#define BT_USE_DOUBLE_PRECISION  // btScalar = double (libLinearMath-float64)\n" : "";
  pre += "#include <LinearMath/btMatrix3x3.h>\n#include <LinearMath/btQuaternion.h>\n";
  const std::string Q = "btQuaternion(q[1], q[2], q[3], q[0])";  // btQuaternion(x, y, z, w): btQuaternion.h:82
  const std::string out4 = "  const T r[4] = {g.w(), g.x(), g.y(), g.z()};\n";
  if (cap == "inverse")
    return make(pre, "btQuaternion::inverse()", "  const btQuaternion g = " + Q + ".inverse();  // btQuaternion(x, y, z, w)\n" + out4);
  if (cap == "normalize")
    return make(pre, "btQuaternion::normalized()",
                "  const btQuaternion g = " + Q + ".normalized();  // btQuaternion(x, y, z, w)\n" + out4);
  if (cap == "to_axis_angle")
    return make(pre, "btQuaternion::getAxis(), btQuaternion::getAngle()",
                "  const btQuaternion g = " + Q + ";  // btQuaternion(x, y, z, w)\n"
                "  const btVector3 ga = g.getAxis();\n  const T axis[3] = {ga.x(), ga.y(), ga.z()};\n"
                "  const T angle = g.getAngle();\n");
  if (cap == "from_matrix")
    return make(pre, "btMatrix3x3::getRotation(btQuaternion&)",
                "  const btMatrix3x3 bm(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);  // row major\n"
                "  btQuaternion g;\n  bm.getRotation(g);\n" + out4);
  if (cap == "rotation_between")
    return make(pre, "shortestArcQuatNormalize2(btVector3&, btVector3&)",
                "  btVector3 v0(a[0], a[1], a[2]), v1(b[0], b[1], b[2]);  // normalized in place by the call\n"
                "  const btQuaternion g = shortestArcQuatNormalize2(v0, v1);\n" + out4);
  if (cap == "nearest_rotation") {
    if (precision != "double") {
      why_not = "Bullet's polarDecompose is mapped in double only";
      return std::nullopt;
    }
    return make(pre + "#include <LinearMath/btPolarDecomposition.h>\n", "polarDecompose(const btMatrix3x3&, btMatrix3x3& u, btMatrix3x3& h)",
                "  const btMatrix3x3 bm(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);  // row major\n"
                "  btMatrix3x3 u, h;\n  polarDecompose(bm, u, h);  // bm = u h, u the nearest orthogonal matrix\n"
                "  T r[3][3];\n  " + for_ij + "r[i][j] = u.getRow(i)[j];\n");
  }
  if (cap == "interpolate") {
    if (arg != "slerp") {
      why_not = "Bullet has no interpolator '" + arg + "'";
      return std::nullopt;
    }
    return make(pre, "btQuaternion::slerp(q, t)",
                "  const btQuaternion g = btQuaternion(p[1], p[2], p[3], p[0]).slerp(" + Q + ", t);  // btQuaternion(x, y, z, w)\n" + out4,
                "// Expected: slerp along the short arc (btQuaternion.h:588-594 blends towards -q when p.q < 0): the\n"
                "// unit quaternion a fraction t of the way from p to +-q at constant angular velocity.\n");
  }
  if (cap == "euler.from_quat") {
    const auto s = parse_sequence(arg);
    if (s && s->intrinsic && s->axes == "zyx" && starts_with(functions, "btQuaternion::setEulerZYX"))
      return make(pre, "btQuaternion::getEulerZYX(yawZ, pitchY, rollX)",
                  "  T yaw = 0, pitch = 0, roll = 0;\n  " + Q + ".getEulerZYX(yaw, pitch, roll);  // btQuaternion(x, y, z, w)\n"
                  "  const T r[3] = {yaw, pitch, roll};\n",
                  euler_why(*s, "yaw", "pitch", "roll"));
    if (s && s->intrinsic && s->axes == "zyx" && starts_with(functions, "btMatrix3x3::setEulerYPR"))
      return make(pre, "btMatrix3x3(q).getEulerYPR(yaw, pitch, roll)",
                  "  T yaw = 0, pitch = 0, roll = 0;\n  btMatrix3x3(" + Q + ").getEulerYPR(yaw, pitch, roll);  // btQuaternion(x, y, z, w)\n"
                  "  const T r[3] = {yaw, pitch, roll};\n",
                  euler_why(*s, "yaw", "pitch", "roll"));
    if (s && !s->intrinsic && s->axes == "xyz" && starts_with(functions, "btMatrix3x3::setEulerZYX")) {
      const std::string n = contains(functions, "solution_number = 2") ? "2" : "1";
      return make(pre, "btMatrix3x3(q).getEulerZYX(yaw, pitch, roll, " + n + ")",
                  "  T yaw = 0, pitch = 0, roll = 0;\n  btMatrix3x3(" + Q + ").getEulerZYX(yaw, pitch, roll, " + n +
                      ");  // btQuaternion(x, y, z, w)\n"
                      "  const T r[3] = {roll, pitch, yaw};  // orient's order for extrinsic x-y-z\n",
                  euler_why(*s, "roll", "pitch", "yaw"));
    }
    why_not = "no Bullet Euler template for " + arg + " (" + functions + ")";
    return std::nullopt;
  }
  why_not = "no Bullet template for " + cap;
  return std::nullopt;
}

// ---- tf2 0.7.6 LinearMath, double (properties/backends/tf2.hpp) -------------------------------
std::optional<Call> tf2(const std::string& cap, const std::string& arg, const std::string& functions,
                        std::string& why_not) {
  const std::string pre = "#include <tf2/LinearMath/Matrix3x3.h>\n#include <tf2/LinearMath/Quaternion.h>\n";
  const std::string Q = "tf2::Quaternion(q[1], q[2], q[3], q[0])";  // Quaternion(x, y, z, w): Quaternion.h:38
  const std::string out4 = "  const T r[4] = {g.w(), g.x(), g.y(), g.z()};\n";
  if (cap == "inverse")
    return make(pre, "tf2::Quaternion::inverse()", "  const tf2::Quaternion g = " + Q + ".inverse();  // Quaternion(x, y, z, w)\n" + out4);
  if (cap == "normalize")
    return make(pre, "tf2::Quaternion::normalized()",
                "  const tf2::Quaternion g = " + Q + ".normalized();  // Quaternion(x, y, z, w)\n" + out4);
  if (cap == "to_axis_angle")
    return make(pre, "tf2::Quaternion::getAxis(), tf2::Quaternion::getAngle()",
                "  const tf2::Quaternion g = " + Q + ";  // Quaternion(x, y, z, w)\n"
                "  const tf2::Vector3 ga = g.getAxis();\n  const T axis[3] = {ga.x(), ga.y(), ga.z()};\n"
                "  const T angle = g.getAngle();\n");
  if (cap == "from_matrix")
    return make(pre, "tf2::Matrix3x3::getRotation(Quaternion&)",
                "  const tf2::Matrix3x3 tm(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);  // row major\n"
                "  tf2::Quaternion g;\n  tm.getRotation(g);\n" + out4);
  if (cap == "rotation_between")
    return make(pre, "tf2::shortestArcQuatNormalize2(Vector3&, Vector3&)",
                "  tf2::Vector3 v0(a[0], a[1], a[2]), v1(b[0], b[1], b[2]);  // normalized in place by the call\n"
                "  const tf2::Quaternion g = tf2::shortestArcQuatNormalize2(v0, v1);\n" + out4);
  if (cap == "interpolate") {
    if (arg != "slerp") {
      why_not = "tf2 has no interpolator '" + arg + "'";
      return std::nullopt;
    }
    return make(pre, "tf2::Quaternion::slerp(q, t)",
                "  const tf2::Quaternion g = tf2::Quaternion(p[1], p[2], p[3], p[0]).slerp(" + Q + ", t);  // Quaternion(x, y, z, w)\n" + out4,
                "// Expected: slerp along the short arc (Quaternion.h:316-340 blends towards -q when p.q < 0): the\n"
                "// unit quaternion a fraction t of the way from p to +-q at constant angular velocity.\n");
  }
  if (cap == "euler.from_quat") {
    const auto s = parse_sequence(arg);
    if (s && !s->intrinsic && s->axes == "xyz" && starts_with(functions, "tf2::Quaternion::setRPY"))
      return make(pre, "tf2::Matrix3x3(q).getRPY(roll, pitch, yaw)",
                  "  T roll = 0, pitch = 0, yaw = 0;\n  tf2::Matrix3x3(" + Q + ").getRPY(roll, pitch, yaw);  // Quaternion(x, y, z, w)\n"
                  "  const T r[3] = {roll, pitch, yaw};\n",
                  euler_why(*s, "roll", "pitch", "yaw"));
    if (s && !s->intrinsic && s->axes == "xyz" && starts_with(functions, "tf2::Matrix3x3::setRPY"))
      return make(pre, "tf2::Matrix3x3(q).getRPY(roll, pitch, yaw, 2)",
                  "  T roll = 0, pitch = 0, yaw = 0;\n  tf2::Matrix3x3(" + Q + ").getRPY(roll, pitch, yaw, 2);  // Quaternion(x, y, z, w)\n"
                  "  const T r[3] = {roll, pitch, yaw};\n",
                  euler_why(*s, "roll", "pitch", "yaw"));
    if (s && s->intrinsic && s->axes == "zyx" && starts_with(functions, "tf2::Matrix3x3::setEulerYPR"))
      return make(pre, "tf2::Matrix3x3(q).getEulerYPR(yaw, pitch, roll)",
                  "  T yaw = 0, pitch = 0, roll = 0;\n  tf2::Matrix3x3(" + Q + ").getEulerYPR(yaw, pitch, roll);  // Quaternion(x, y, z, w)\n"
                  "  const T r[3] = {yaw, pitch, roll};\n",
                  euler_why(*s, "yaw", "pitch", "roll"));
    why_not = "no tf2 Euler template for " + arg + " (" + functions + ")";
    return std::nullopt;
  }
  why_not = "no tf2 template for " + cap;
  return std::nullopt;
}

// ---- Eigen 3.4 (properties/backends/eigen.hpp) -----------------------------------------------
std::optional<Call> eigen(const std::string& cap, const std::string& arg, const std::string& functions,
                          std::string& why_not) {
  const std::string pre = "#include <Eigen/Geometry>\n";
  const std::string Q = "Eigen::Quaternion<T>(q[0], q[1], q[2], q[3])";  // Quaternion(w, x, y, z): Quaternion.h:297
  const std::string out4 = "  const T r[4] = {g.w(), g.x(), g.y(), g.z()};\n";
  if (cap == "inverse")
    return make(pre, "Eigen::Quaternion::inverse()",
                "  const Eigen::Quaternion<T> g = " + Q + ".inverse();  // Quaternion(w, x, y, z)\n" + out4);
  if (cap == "conjugate")
    return make(pre, "Eigen::Quaternion::conjugate()",
                "  const Eigen::Quaternion<T> g = " + Q + ".conjugate();  // Quaternion(w, x, y, z)\n" + out4);
  if (cap == "normalize")
    return make(pre, "Eigen::Quaternion::normalized()",
                "  const Eigen::Quaternion<T> g = " + Q + ".normalized();  // Quaternion(w, x, y, z)\n" + out4);
  if (cap == "to_axis_angle")
    return make(pre, "Eigen::AngleAxis(Quaternion)",
                "  const Eigen::AngleAxis<T> aa(" + Q + ");  // Quaternion(w, x, y, z)\n"
                "  const T axis[3] = {aa.axis().x(), aa.axis().y(), aa.axis().z()};\n  const T angle = aa.angle();\n");
  if (cap == "from_matrix")
    return make(pre, "Eigen::Quaternion(const Matrix3&)",
                "  Eigen::Matrix<T, 3, 3> em;\n  " + std::string(for_ij) + "em(i, j) = m[i][j];\n"
                "  const Eigen::Quaternion<T> g(em);\n" + out4);
  if (cap == "to_matrix")
    return make(pre, "Eigen::Quaternion::toRotationMatrix()",
                "  const Eigen::Matrix<T, 3, 3> em = " + Q + ".toRotationMatrix();  // Quaternion(w, x, y, z)\n"
                "  T r[3][3];\n  " + for_ij + "r[i][j] = em(i, j);\n");
  if (cap == "rotation_between")
    return make(pre, "Eigen::Quaternion::FromTwoVectors(a, b)",
                "  const Eigen::Quaternion<T> g = Eigen::Quaternion<T>::FromTwoVectors(Eigen::Matrix<T, 3, 1>(a[0], a[1], a[2]),\n"
                "                                                                      Eigen::Matrix<T, 3, 1>(b[0], b[1], b[2]));\n" + out4);
  if (cap == "interpolate") {
    if (arg != "slerp") {
      why_not = "Eigen has no interpolator '" + arg + "'";
      return std::nullopt;
    }
    return make(pre, "Eigen::Quaternion::slerp(t, other)",
                "  const Eigen::Quaternion<T> g = Eigen::Quaternion<T>(p[0], p[1], p[2], p[3]).slerp(t, " + Q +
                    ");  // Quaternion(w, x, y, z)\n" + out4,
                "// Expected: slerp along the short arc (Quaternion.h:807 negates q's weight when p.q < 0): the unit\n"
                "// quaternion a fraction t of the way from p to +-q at constant angular velocity.\n");
  }
  if (cap == "euler.from_quat") {
    const auto s = parse_sequence(arg);
    if (s && s->intrinsic && starts_with(functions, "AngleAxis*AngleAxis*AngleAxis")) {
      const std::string idx = std::to_string(axis_index(s->axes[0])) + ", " + std::to_string(axis_index(s->axes[1])) + ", " +
                              std::to_string(axis_index(s->axes[2]));
      return make(pre, "Quaternion::toRotationMatrix().eulerAngles(" + idx + ")",
                  "  const Eigen::Matrix<T, 3, 1> ea = " + Q + ".toRotationMatrix().eulerAngles(" + idx +
                      ");  // Quaternion(w, x, y, z)\n  const T r[3] = {ea[0], ea[1], ea[2]};\n",
                  "// Expected: angles whose rotation " + euler_meaning(*s, "ea[0]", "ea[1]", "ea[2]") +
                      " is q's rotation\n// (EulerAngles.h:26-28; documented ranges [0:pi]x[-pi:pi]x[-pi:pi]).\n");
    }
    if (s && s->intrinsic && starts_with(functions, "Eigen::EulerAngles<T, EulerSystem>")) {
      const std::string sys = "Eigen::EulerSystem<Eigen::EULER_" + upper(s->axes.substr(0, 1)) + ", Eigen::EULER_" +
                              upper(s->axes.substr(1, 1)) + ", Eigen::EULER_" + upper(s->axes.substr(2, 1)) + ">";
      return make(pre + "#include <unsupported/Eigen/EulerAngles>\n", "Eigen::EulerAngles<T, " + sys + ">(Quaternion)",
                  "  const Eigen::EulerAngles<T, " + sys + "> ea(" + Q + ");  // Quaternion(w, x, y, z)\n"
                  "  const T r[3] = {ea.alpha(), ea.beta(), ea.gamma()};\n",
                  euler_why(*s, "alpha", "beta", "gamma"));
    }
    why_not = "no Eigen Euler template for " + arg + " (" + functions + ")";
    return std::nullopt;
  }
  why_not = "no Eigen template for " + cap;
  return std::nullopt;
}

// ---- OpenSceneGraph 3.6.5, double (properties/backends/osg.hpp) -------------------------------
std::optional<Call> osg(const std::string& cap, const std::string& arg, std::string& why_not) {
  const std::string pre = "#include <osg/Matrixd>\n#include <osg/Quat>\n#include <osg/Vec3d>\n";
  const std::string Q = "osg::Quat(q[1], q[2], q[3], q[0])";  // Quat(x, y, z, w): osg/Quat:48
  const std::string out4 = "  const T r[4] = {g.w(), g.x(), g.y(), g.z()};\n";
  if (cap == "inverse")
    return make(pre, "osg::Quat::inverse()", "  const osg::Quat g = " + Q + ".inverse();  // Quat(x, y, z, w)\n" + out4);
  if (cap == "conjugate")
    return make(pre, "osg::Quat::conj()", "  const osg::Quat g = " + Q + ".conj();  // Quat(x, y, z, w)\n" + out4);
  if (cap == "to_axis_angle")
    return make(pre, "osg::Quat::getRotate(angle, Vec3d)",
                "  T angle = 0;\n  osg::Vec3d ga;\n  " + Q + ".getRotate(angle, ga);  // Quat(x, y, z, w)\n"
                "  const T axis[3] = {ga.x(), ga.y(), ga.z()};\n");
  if (cap == "rotation_between")
    return make(pre, "osg::Quat::makeRotate(Vec3d, Vec3d)",
                "  osg::Quat g;\n  g.makeRotate(osg::Vec3d(a[0], a[1], a[2]), osg::Vec3d(b[0], b[1], b[2]));\n" + out4);
  if (cap == "from_matrix")
    return make(pre, "osg::Matrixd::getRotate()",
                "  osg::Matrixd om;  // identity; OSG multiplies row vectors, so m[i][j] is om(j, i)\n  " + std::string(for_ij) +
                    "om(j, i) = m[i][j];\n  const osg::Quat g = om.getRotate();\n" + out4);
  if (cap == "orthonormalize")
    return make(pre, "osg::Matrixd::orthoNormalize(Matrixd)",
                "  osg::Matrixd om;  // identity; OSG multiplies row vectors, so m[i][j] is om(j, i)\n  " + std::string(for_ij) +
                    "om(j, i) = m[i][j];\n  osg::Matrixd on;\n  on.orthoNormalize(om);\n"
                    "  T r[3][3];\n  " + for_ij + "r[i][j] = on(j, i);\n",
                "// Expected: the orthonormalization of the rotation-and-scale matrix (Gram-Schmidt on the columns,\n"
                "// orient::orthonormalized): a rotation matrix close to m (osg/Matrixd:251 \"ortho-normalize the 3x3 rotation\").\n");
  if (cap == "interpolate") {
    if (arg != "slerp") {
      why_not = "OSG has no interpolator '" + arg + "'";
      return std::nullopt;
    }
    return make(pre, "osg::Quat::slerp(t, from, to)",
                "  osg::Quat g;\n  g.slerp(t, osg::Quat(p[1], p[2], p[3], p[0]), " + Q + ");  // Quat(x, y, z, w)\n" + out4,
                "// Expected: slerp along the short arc (OSG flips `to` when from.to < 0): the unit quaternion a\n"
                "// fraction t of the way from p to +-q at constant angular velocity.\n");
  }
  why_not = "no OSG template for " + cap;
  return std::nullopt;
}

// ---- OGRE 1.12, float (properties/backends/ogre.hpp) ------------------------------------------
std::optional<Call> ogre(const std::string& cap, const std::string& arg, const std::string& functions,
                         std::string& why_not) {
  const std::string pre = "#include <OgreMatrix3.h>\n#include <OgreQuaternion.h>\n#include <OgreVector.h>\n";
  const std::string Q = "Ogre::Quaternion(q[0], q[1], q[2], q[3])";  // Quaternion(w, x, y, z): OgreQuaternion.h:69
  const std::string out4 = "  const T r[4] = {g.w, g.x, g.y, g.z};\n";
  if (cap == "inverse")
    return make(pre, "Ogre::Quaternion::Inverse()", "  const Ogre::Quaternion g = " + Q + ".Inverse();  // Quaternion(w, x, y, z)\n" + out4);
  if (cap == "conjugate")
    return make(pre, "Ogre::Quaternion::UnitInverse()",
                "  const Ogre::Quaternion g = " + Q + ".UnitInverse();  // Quaternion(w, x, y, z)\n" + out4);
  if (cap == "to_axis_angle")
    return make(pre, "Ogre::Quaternion::ToAngleAxis(Radian&, Vector3&)",
                "  Ogre::Radian ra;\n  Ogre::Vector3 ga;\n  " + Q + ".ToAngleAxis(ra, ga);  // Quaternion(w, x, y, z)\n"
                "  const T axis[3] = {ga.x, ga.y, ga.z};\n  const T angle = ra.valueRadians();\n");
  if (cap == "to_rotation_vector")
    return make(pre, "Ogre::Quaternion::Log(), times 2",
                "  const Ogre::Quaternion g = " + Q + ".Log();  // Quaternion(w, x, y, z)\n"
                "  const T r[3] = {2.0f * g.x, 2.0f * g.y, 2.0f * g.z};  // the rotation vector is 2 log(q)\n");
  if (cap == "from_rotation_vector")
    return make(pre, "Ogre::Quaternion::Exp() of (0, v/2)",
                "  const Ogre::Quaternion g = Ogre::Quaternion(0.0f, v[0] / 2.0f, v[1] / 2.0f, v[2] / 2.0f).Exp();\n" + out4);
  if (cap == "rotation_between")
    return make(pre, "Ogre::Vector3::getRotationTo(dest)",
                "  const Ogre::Quaternion g = Ogre::Vector3(a[0], a[1], a[2]).getRotationTo(Ogre::Vector3(b[0], b[1], b[2]));\n" + out4);
  if (cap == "from_matrix")
    return make(pre, "Ogre::Quaternion::FromRotationMatrix(Matrix3)",
                "  Ogre::Matrix3 om;\n  " + std::string(for_ij) + "om[i][j] = m[i][j];  // row-major, column vectors\n"
                "  Ogre::Quaternion g;\n  g.FromRotationMatrix(om);\n" + out4);
  if (cap == "orthonormalize")
    return make(pre, "Ogre::Matrix3::orthonormalised()",
                "  Ogre::Matrix3 om;\n  " + std::string(for_ij) + "om[i][j] = m[i][j];  // row-major, column vectors\n"
                "  const Ogre::Matrix3 on = om.orthonormalised();\n  T r[3][3];\n  " + for_ij + "r[i][j] = on[i][j];\n",
                "// Expected: Gram-Schmidt on the columns (OgreMatrix3.h:188-214): q0 = c0/|c0|, q1 = c1 - (q0.c1) q0\n"
                "// normalized, q2 likewise; orient::orthonormalized in MPFR.\n");
  if (cap == "interpolate") {
    std::string fn, call;
    if (arg == "slerp" || arg == "slerp_shortest") {
      fn = arg == "slerp" ? "Ogre::Quaternion::Slerp(t, p, q)" : "Ogre::Quaternion::Slerp(t, p, q, true)";
      call = std::string("Ogre::Quaternion::Slerp(t, P, Q") + (arg == "slerp" ? "" : ", true") + ")";
    } else if (arg == "nlerp" || arg == "nlerp_shortest") {
      fn = arg == "nlerp" ? "Ogre::Quaternion::nlerp(t, p, q)" : "Ogre::Quaternion::nlerp(t, p, q, true)";
      call = std::string("Ogre::Quaternion::nlerp(t, P, Q") + (arg == "nlerp" ? "" : ", true") + ")";
    } else if (arg == "slerp_extra_spins_0") {
      fn = "Ogre::Quaternion::SlerpExtraSpins(t, p, q, 0)";
      call = "Ogre::Quaternion::SlerpExtraSpins(t, P, Q, 0)";
    } else {
      why_not = "OGRE has no interpolator '" + arg + "'";
      return std::nullopt;
    }
    const bool shortest = contains(arg, "shortest");
    const bool nl = starts_with(arg, "nlerp");
    std::string why = nl ? std::string("// Expected: normalize((1 - t) p + t q') with q' = ") +
                               (shortest ? "+-q on p's side" : "q (shortestPath = false: no flip)") +
                               " (OgreQuaternion.h:320-333), exactly.\n"
                         : std::string("// Expected: slerp ") +
                               (shortest ? "along the short arc" : "along the given sign (shortestPath = false: the long way for p.q < 0)") +
                               ": the unit quaternion\n// a fraction t of the way from p to q at constant angular velocity "
                               "(\"Slerp(0, A, B) = A, Slerp(1, A, B) = B\").\n";
    return make(pre, fn,
                "  const Ogre::Quaternion P(p[0], p[1], p[2], p[3]), Q(q[0], q[1], q[2], q[3]);  // Quaternion(w, x, y, z)\n"
                "  const Ogre::Quaternion g = " + call + ";\n" + out4,
                why);
  }
  if (cap == "euler.from_quat" || cap == "euler.gimbal_lock") {
    const auto s = parse_sequence(arg);
    const std::string tag = "Matrix3::ToEulerAngles";
    const std::size_t at = functions.rfind(tag);
    if (s && s->intrinsic && at != std::string::npos && functions.substr(at + tag.size()) == upper(s->axes)) {
      const std::string abc = upper(s->axes);
      const std::string head = "  Ogre::Matrix3 om;\n  " + Q + ".ToRotationMatrix(om);  // Quaternion(w, x, y, z)\n"
                               "  Ogre::Radian a0, a1, a2;\n";
      if (cap == "euler.gimbal_lock")
        return make(pre, "Ogre::Matrix3::ToEulerAngles" + abc + " (returns false at gimbal lock)",
                    head + "  const bool locked = !om.ToEulerAngles" + abc + "(a0, a1, a2);  // false: \"not a unique solution\"\n",
                    "// Expected: ToEulerAngles" + abc + " returns false (lock) when the middle angle is within 2 eps of\n"
                    "// +-pi/2 and true when it is 16 eps or more away (orient's distance D from lock, in MPFR).\n");
      return make(pre, "Quaternion::ToRotationMatrix + Matrix3::ToEulerAngles" + abc,
                  head + "  om.ToEulerAngles" + abc + "(a0, a1, a2);\n"
                         "  const T r[3] = {a0.valueRadians(), a1.valueRadians(), a2.valueRadians()};\n",
                  euler_why(*s, "a0", "a1", "a2"));
    }
    if (cap == "euler.from_quat" && s && !s->intrinsic && s->axes == "xyz" && contains(functions, "getPitch"))
      return make(pre, "Ogre::Quaternion::getPitch/getYaw/getRoll(false)",
                  "  const Ogre::Quaternion g = " + Q + ";  // Quaternion(w, x, y, z)\n"
                  "  const T r[3] = {g.getPitch(false).valueRadians(), g.getYaw(false).valueRadians(), g.getRoll(false).valueRadians()};\n",
                  euler_why(*s, "pitch", "yaw", "roll"));
    why_not = "no OGRE Euler template for " + arg + " (" + functions + ")";
    return std::nullopt;
  }
  why_not = "no OGRE template for " + cap;
  return std::nullopt;
}

// ---- assimp 5.2 (properties/backends/assimp.hpp) ---------------------------------------------
std::optional<Call> assimp(const std::string& cap, const std::string& arg, const std::string& functions,
                           std::string& why_not) {
  // The adapter's include order: the .inl files use each other's operators.
  const std::string pre =
      "#include <assimp/defs.h>\n#include <assimp/vector3.h>\n#include <assimp/matrix3x3.h>\n#include <assimp/matrix4x4.h>\n"
      "#include <assimp/quaternion.h>\n#include <assimp/vector3.inl>\n#include <assimp/matrix3x3.inl>\n"
      "#include <assimp/matrix4x4.inl>\n#include <assimp/quaternion.inl>\n";
  const std::string Q = "aiQuaterniont<T>(q[0], q[1], q[2], q[3])";  // aiQuaterniont(w, x, y, z): quaternion.h:69
  const std::string out4 = "  const T r[4] = {g.w, g.x, g.y, g.z};\n";
  // aiMatrix4x4t(scaling, rotation, position): the 4x4 matrix that Decompose takes (matrix4x4.inl:107).
  const std::string trafo = "  const aiMatrix4x4t<T> trafo(aiVector3t<T>(T(1), T(1), T(1)), " + Q +
                            ", aiVector3t<T>(T(0), T(0), T(0)));  // aiQuaterniont(w, x, y, z)\n";
  if (cap == "normalize")
    return make(pre, "aiQuaterniont::Normalize()", "  aiQuaterniont<T> g = " + Q + ";  // aiQuaterniont(w, x, y, z)\n  g.Normalize();\n" + out4);
  if (cap == "to_axis_angle")
    return make(pre, "aiMatrix4x4t::Decompose(scaling, axis, angle, position)",
                trafo + "  aiVector3t<T> scaling, ga, position;\n  T angle = 0;\n  trafo.Decompose(scaling, ga, angle, position);\n"
                        "  const T axis[3] = {ga.x, ga.y, ga.z};\n");
  if (cap == "from_matrix")
    return make(pre, "aiQuaterniont(const aiMatrix3x3t&)",
                "  const aiMatrix3x3t<T> am(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);  // rows\n"
                "  const aiQuaterniont<T> g(am);\n" + out4);
  if (cap == "rotation_between") {
    Call c = make(pre, "aiMatrix3x3t::FromToMatrix + aiQuaterniont(const aiMatrix3x3t&)",
                  "  aiMatrix3x3t<T> am;\n  aiMatrix3x3t<T>::FromToMatrix(aiVector3t<T>(a[0], a[1], a[2]), aiVector3t<T>(b[0], b[1], b[2]), am);\n"
                  "  const aiQuaterniont<T> g(am);\n" + out4);
    c.normalized_vectors = true;  // matrix3x3.h:151 requires normalized vectors
    return c;
  }
  if (cap == "interpolate") {
    if (arg != "slerp") {
      why_not = "assimp has no interpolator '" + arg + "'";
      return std::nullopt;
    }
    return make(pre, "aiQuaterniont::Interpolate(out, start, end, factor)",
                "  aiQuaterniont<T> g;\n  aiQuaterniont<T>::Interpolate(g, aiQuaterniont<T>(p[0], p[1], p[2], p[3]), " + Q +
                    ", t);  // aiQuaterniont(w, x, y, z)\n" + out4,
                "// Expected: slerp along the short arc (\"a spherical interpolation\", quaternion.inl:222): the unit\n"
                "// quaternion a fraction t of the way from p to +-q at constant angular velocity.\n");
  }
  if (cap == "euler.from_quat") {
    const auto s = parse_sequence(arg);
    if (s && !s->intrinsic && s->axes == "xyz" && starts_with(functions, "aiMatrix4x4t::FromEulerAnglesXYZ"))
      return make(pre, "aiMatrix4x4t::Decompose(scaling, rotation, position)",
                  trafo + "  aiVector3t<T> scaling, rotation, position;\n  trafo.Decompose(scaling, rotation, position);\n"
                          "  const T r[3] = {rotation.x, rotation.y, rotation.z};\n",
                  euler_why(*s, "rotation.x", "rotation.y", "rotation.z"));
    why_not = "no assimp Euler template for " + arg + " (" + functions + ")";
    return std::nullopt;
  }
  why_not = "no assimp template for " + cap;
  return std::nullopt;
}

// ---- orocos KDL 1.5, double (properties/backends/kdl.hpp) -------------------------------------
std::optional<Call> kdl(const std::string& cap, const std::string& arg, const std::string& functions,
                        std::string& why_not) {
  const std::string pre = "#include <kdl/frames.hpp>\n";
  const std::string Q = "KDL::Rotation::Quaternion(q[1], q[2], q[3], q[0])";  // Quaternion(x, y, z, w): frames.hpp:419
  const std::string out4 = "  double x = 0, y = 0, z = 0, w = 0;\n  g.GetQuaternion(x, y, z, w);\n  const T r[4] = {w, x, y, z};\n";
  if (cap == "to_axis_angle")
    return make(pre, "KDL::Rotation::Quaternion, KDL::Rotation::GetRotAngle(axis)",
                "  KDL::Vector ga;\n  const T angle = " + Q + ".GetRotAngle(ga);  // Quaternion(x, y, z, w)\n"
                "  const T axis[3] = {ga.x(), ga.y(), ga.z()};\n");
  if (cap == "to_rotation_vector")
    return make(pre, "KDL::Rotation::Quaternion, KDL::Rotation::GetRot()",
                "  const KDL::Vector g = " + Q + ".GetRot();  // Quaternion(x, y, z, w)\n  const T r[3] = {g.x(), g.y(), g.z()};\n");
  if (cap == "from_rotation_vector")
    return make(pre, "KDL::Rot(Vector), KDL::Rotation::GetQuaternion",
                "  const KDL::Rotation g = KDL::Rot(KDL::Vector(v[0], v[1], v[2]));\n" + out4);
  if (cap == "from_matrix")
    return make(pre, "KDL::Rotation::GetQuaternion(x, y, z, w)",
                "  KDL::Rotation g;\n  " + std::string(for_ij) + "g(i, j) = m[i][j];\n" + out4);
  if (cap == "interpolate_matrices")
    return make(pre + "#include <kdl/rotational_interpolation_sa.hpp>\n",
                "KDL::RotationalInterpolation_SingleAxis::SetStartEnd, Pos(t * Angle())",
                "  KDL::Rotation A, B;\n  " + std::string(for_ij) + "A(i, j) = a[i][j], B(i, j) = b[i][j];\n"
                "  KDL::RotationalInterpolation_SingleAxis sa;\n  sa.SetStartEnd(A, B);\n"
                "  const KDL::Rotation g = sa.Pos(t * sa.Angle());  // Pos takes the angle turned, not a fraction\n"
                "  T r[3][3];\n  " + for_ij + "r[i][j] = g(i, j);\n",
                "// Expected: the rotation a fraction t of the way from A to B about the single axis of A^T B\n"
                "// (orient::interpolate_matrices of the nearest rotations, in MPFR).\n");
  if (cap == "interpolate") {
    if (arg != "single_axis") {
      why_not = "KDL has no interpolator '" + arg + "'";
      return std::nullopt;
    }
    return make(pre + "#include <kdl/rotational_interpolation_sa.hpp>\n",
                "KDL::RotationalInterpolation_SingleAxis::SetStartEnd, Pos(t * Angle())",
                "  KDL::RotationalInterpolation_SingleAxis sa;\n"
                "  sa.SetStartEnd(KDL::Rotation::Quaternion(p[1], p[2], p[3], p[0]), " + Q + ");  // Quaternion(x, y, z, w)\n"
                "  const KDL::Rotation g = sa.Pos(t * sa.Angle());  // Pos takes the angle turned, not a fraction\n" + out4,
                "// Expected: slerp of the rotations along the short arc: the rotation a fraction t of the way from\n"
                "// p's to q's at constant angular velocity (the sign of the quaternions does not matter).\n");
  }
  if (cap == "euler.from_quat") {
    const auto s = parse_sequence(arg);
    const std::map<std::string, std::pair<std::string, std::string>> getters{
        {"extrinsic xyz|KDL::Rotation::RPY", {"GetRPY", "roll, pitch, yaw"}},
        {"intrinsic zyx|KDL::Rotation::EulerZYX", {"GetEulerZYX", "alfa, beta, gamma"}},
        {"intrinsic zyz|KDL::Rotation::EulerZYZ", {"GetEulerZYZ", "alpha, beta, gamma"}}};
    for (const auto& [key, g] : getters) {
      const std::string seq = key.substr(0, key.find('|')), prefix = key.substr(key.find('|') + 1);
      if (s && arg == seq && starts_with(functions, prefix)) {
        const std::string& names = g.second;
        const std::string n0 = names.substr(0, names.find(',')), n2 = names.substr(names.rfind(' ') + 1);
        const std::string n1 = names.substr(names.find(' ') + 1, names.rfind(',') - names.find(' ') - 1);
        return make(pre, "KDL::Rotation::Quaternion, KDL::Rotation::" + g.first + "(" + names + ")",
                    "  double " + n0 + " = 0, " + n1 + " = 0, " + n2 + " = 0;\n  " + Q + "." + g.first + "(" + names +
                        ");  // Quaternion(x, y, z, w)\n  const T r[3] = {" + names + "};\n",
                    euler_why(*s, n0, n1, n2));
      }
    }
    why_not = "no KDL Euler template for " + arg + " (" + functions + ")";
    return std::nullopt;
  }
  why_not = "no KDL template for " + cap;
  return std::nullopt;
}

// ---- Boost.Math quaternion 1.74 (properties/backends/boost_quaternion.hpp) --------------------
std::optional<Call> boost_quaternion(const std::string& cap, std::string& why_not) {
  const std::string pre = "#include <boost/math/quaternion.hpp>\n";
  const std::string Q = "boost::math::quaternion<T>(q[0], q[1], q[2], q[3])";  // quaternion(a, b, c, d), a real: :89
  const std::string out4 = "  const T r[4] = {g.R_component_1(), g.R_component_2(), g.R_component_3(), g.R_component_4()};\n";
  if (cap == "inverse")
    return make(pre, "boost::math::operator/(T, quaternion) (1 / q)",
                "  const boost::math::quaternion<T> g = T(1) / " + Q + ";  // quaternion(w, x, y, z)\n" + out4);
  if (cap == "conjugate")
    return make(pre, "boost::math::conj(quaternion)",
                "  const boost::math::quaternion<T> g = boost::math::conj(" + Q + ");  // quaternion(w, x, y, z)\n" + out4);
  if (cap == "normalize")
    return make(pre, "boost::math::abs(quaternion), operator/(quaternion, T)",
                "  const boost::math::quaternion<T> b = " + Q + ";  // quaternion(w, x, y, z)\n"
                "  const boost::math::quaternion<T> g = b / boost::math::abs(b);\n" + out4);
  if (cap == "from_rotation_vector")
    return make(pre, "boost::math::exp(quaternion) of (0, v/2)",
                "  const boost::math::quaternion<T> g = boost::math::exp(boost::math::quaternion<T>(T(0), v[0] / T(2), v[1] / T(2), v[2] / T(2)));\n" +
                    out4);
  why_not = "no Boost.Math quaternion template for " + cap;
  return std::nullopt;
}

}  // namespace

std::optional<Call> call_for(const std::string& library, const std::string& capability, const std::string& functions,
                             const std::string& precision, std::string& why_not) {
  if (precision != "float" && precision != "double") {
    why_not = "precision '" + precision + "' (only float and double have templates)";
    return std::nullopt;
  }
  const auto [cap, arg] = split_capability(capability);
  const auto only = [&](const char* p) {
    if (precision == p) return true;
    why_not = library + " has no " + precision + " backend (" + p + " only)";
    return false;
  };
  if (library == "glm") return glm(cap, arg, functions, why_not);
  if (library == "cglm") return only("float") ? cglm(cap, arg, functions, why_not) : std::nullopt;
  if (library == "bullet") return bullet(cap, arg, functions, precision, why_not);
  if (library == "tf2") return only("double") ? tf2(cap, arg, functions, why_not) : std::nullopt;
  if (library == "eigen") return eigen(cap, arg, functions, why_not);
  if (library == "osg") return only("double") ? osg(cap, arg, why_not) : std::nullopt;
  if (library == "ogre") return only("float") ? ogre(cap, arg, functions, why_not) : std::nullopt;
  if (library == "assimp") return assimp(cap, arg, functions, why_not);
  if (library == "kdl") return only("double") ? kdl(cap, arg, functions, why_not) : std::nullopt;
  if (library == "boost_quaternion") return boost_quaternion(cap, why_not);
  why_not = "no templates for library '" + library + "'";
  return std::nullopt;
}

}  // namespace orientcheck::cli::repro
