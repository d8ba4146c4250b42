// properties/backends/assimp.hpp — assimp 5.2 (libassimp-dev, /usr/include/assimp) as a backend.
//
// assimp's math types are templates on the scalar (aiQuaterniont<TReal>, aiVector3t,
// aiMatrix3x3t, aiMatrix4x4t), implemented inline in the .inl headers, so the adapter exists in
// float and double. Only the version functions (version.h:68-89, aiGetVersion*) are compiled
// into libassimp, which is therefore linked. The adapter only converts between assimp's types
// and orient's and calls the assimp member named in each function. Evidence is the header line
// cited (paths relative to /usr/include/assimp, Debian 5.2.5~ds0, which reports itself as 5.2.4
// through aiGetVersion*) and, for Euler angles, the numerical identification described at
// euler_conventions().
//
// Conventions of assimp, and how they are mapped:
//  * Quaternion argument order: quaternion.h:69 `aiQuaterniont(TReal pw, TReal px, TReal py,
//    TReal pz)`, real part first; members `TReal w, x, y, z` (quaternion.h:125), read by name.
//  * Product: quaternion.inl:280-286 operator* is the Hamilton product (w = w t.w − x t.x −
//    y t.y − z t.z, x = w t.x + x t.w + y t.z − z t.y, ...): ij = k, and `a * b` applies b first.
//  * In-place members: Conjugate() and Normalize() modify *this (quaternion.inl:290, :263); the
//    adapter calls them on a copy. Normalize leaves a zero quaternion unchanged (`if (mag)`).
//  * Vector rotation: Rotate(v) (quaternion.inl:300-307) is the sandwich q·(0, v)·q̄ with the
//    CONJUGATE (right for unit q only), i.e. the active rotation of a column vector. It is
//    assimp's only rotation path and it already is a product sandwich, so there is no
//    independent closed form to compare with: rotate_sandwich is NOT defined (assimp has no
//    quaternion inverse either).
//  * Matrices: aiMatrix3x3t is row-major, a1 a2 a3 the first row (matrix3x3.h:62-66 "This is
//    *always* a row-major matrix", members at :161; operator[] returns the row &a1, &b1, &c1,
//    matrix3x3.inl:108-119), and acts on column vectors: operator*(aiMatrix3x3t, aiVector3t)
//    (vector3.inl:57-63) is res.x = a1 v.x + a2 v.y + a3 v.z. GetMatrix (quaternion.inl:170-184)
//    has a2 = 2(xy − zw), b1 = 2(xy + zw): orient's active matrix_from_quat. So orient's m(r, c)
//    maps element by element to row r, column c (no transposition).
//  * Angles are radians (matrix3x3.h RotationZ "Rotation angle, in radians"; the Euler
//    functions feed the angles to std::sin/std::cos directly).
//  * Transforms: assimp's transform is the 4×4 matrix aiMatrix4x4t, built from (scaling, rotation,
//    position) by its constructor (matrix4x4.h:94, matrix4x4.inl:107: the columns of
//    rotation.GetMatrix() times the scaling, the position in the fourth column: p ↦ R·(s p) + t,
//    orient's apply for a uniform s), applied to a point by operator*(aiMatrix4x4t, aiVector3t)
//    (vector3.inl:68, the 3×4 part on a column vector), composed by aiMatrix4x4t::operator*
//    (matrix4x4.h:117, the right operand applied first), inverted by aiMatrix4x4t::Inverse()
//    (matrix4x4.h:133, the general 4×4 inverse, in place on a copy) and taken back apart by
//    Decompose(scaling, rotation, position) (matrix4x4.h:150, matrix4x4.inl:369-412: the column
//    norms, negated for a negative determinant, then the quaternion of the scale-free 3×3).
//    orient's uniform scale goes in as (s, s, s) and comes back as the decomposed scaling's x (the
//    three agree to rounding for the uniform scales the laws generate). (This adapter used to leave transforms n/a as decomposing "the
//    adapter's" work; Decompose is assimp's own function, so they are mapped now.)
// Capabilities assimp 5.2 lacks, not defined here (their laws are n/a): inverse, rotate_sandwich
// (see above), rotation vectors, nearest rotation and orthonormalization, orient's bad-input
// contract.
#pragma once

// Order matters: the .inl files use each other's operators (matrix3x3.inl needs vector3.inl's
// dot product), as in assimp's own types.h.
// clang-format off
#include <assimp/defs.h>
#include <assimp/vector3.h>
#include <assimp/matrix3x3.h>
#include <assimp/matrix4x4.h>
#include <assimp/quaternion.h>
#include <assimp/vector3.inl>
#include <assimp/matrix3x3.inl>
#include <assimp/matrix4x4.inl>
#include <assimp/quaternion.inl>
#include <assimp/version.h>
// clang-format on

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/vec3.hpp>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace assimp_detail {

/// orient (w, x, y, z) → aiQuaterniont(w, x, y, z) (quaternion.h:69).
template <class T>
aiQuaterniont<T> to_ai(const Quat<T>& q) {
  return aiQuaterniont<T>(q.w, q.x, q.y, q.z);
}
/// aiQuaterniont → orient: the named members w, x, y, z (quaternion.h:125).
template <class T>
Quat<T> from_ai(const aiQuaterniont<T>& q) {
  return {q.w, q.x, q.y, q.z};
}
template <class T>
aiVector3t<T> to_ai(const Vec3<T>& v) {
  return aiVector3t<T>(v.x, v.y, v.z);
}
template <class T>
Vec3<T> from_ai(const aiVector3t<T>& v) {
  return {v.x, v.y, v.z};
}
/// orient's row-major m(r, c) → assimp's row-major a1..c3 (matrix3x3.h:78 constructor, by rows).
template <class T>
aiMatrix3x3t<T> to_ai(const Mat3<T>& m) {
  return aiMatrix3x3t<T>(m.m[0][0], m.m[0][1], m.m[0][2], m.m[1][0], m.m[1][1], m.m[1][2], m.m[2][0], m.m[2][1],
                         m.m[2][2]);
}
template <class T>
Mat3<T> from_ai(const aiMatrix3x3t<T>& a) {
  return Mat3<T>::from_rows({a.a1, a.a2, a.a3}, {a.b1, a.b2, a.b3}, {a.c1, a.c2, a.c3});
}
/// The 4×4 matrix of rotation q with unit scaling and no translation, built by assimp itself:
/// aiMatrix4x4t(scaling, rotation, position) (matrix4x4.inl:107, rotation.GetMatrix() inside).
/// The Decompose functions (assimp's only Euler and axis-angle extractors) take a 4×4 matrix.
template <class T>
aiMatrix4x4t<T> trafo_of(const Quat<T>& q) {
  return aiMatrix4x4t<T>(aiVector3t<T>(T(1), T(1), T(1)), to_ai(q), aiVector3t<T>(T(0), T(0), T(0)));
}

/// orient's Transform → aiMatrix4x4t(scaling (s, s, s), rotation, position) (matrix4x4.inl:107).
template <class T>
aiMatrix4x4t<T> matrix_of(const Transform<T>& a) {
  return aiMatrix4x4t<T>(aiVector3t<T>(a.scale, a.scale, a.scale), to_ai(a.rotation), to_ai(a.translation));
}
/// aiMatrix4x4t::Decompose(scaling, rotation, position) (matrix4x4.inl:401) → orient's Transform;
/// the uniform scale is the decomposed scaling's x.
template <class T>
Transform<T> decomposed(const aiMatrix4x4t<T>& m) {
  aiVector3t<T> scaling, position;
  aiQuaterniont<T> rotation;
  m.Decompose(scaling, rotation, position);
  return Transform<T>{from_ai(position), from_ai(rotation), scaling.x};
}
}  // namespace assimp_detail

template <class T>
struct AssimpBackend {
  using scalar = T;
  static constexpr std::string_view name = "assimp";
  // version.h:68-89 (compiled into libassimp); the revision is the git hash, 0 in Debian's build.
  static std::string version() {
    return std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor()) + "." +
           std::to_string(aiGetVersionPatch());
  }

  // quaternion.inl:280 operator*: Hamilton (see the header comment).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return assimp_detail::from_ai(assimp_detail::to_ai(a) * assimp_detail::to_ai(b));
  }
  // quaternion.inl:290 Conjugate(), in place on a copy: (w, −x, −y, −z).
  static Quat<T> conjugate(const Quat<T>& q) {
    aiQuaterniont<T> a = assimp_detail::to_ai(q);
    a.Conjugate();
    return assimp_detail::from_ai(a);
  }
  // quaternion.inl:263 Normalize(), in place on a copy: q / |q| (unscaled sum of squares); a zero
  // quaternion is returned unchanged.
  static Quat<T> normalize(const Quat<T>& q) {
    aiQuaterniont<T> a = assimp_detail::to_ai(q);
    a.Normalize();
    return assimp_detail::from_ai(a);
  }
  // quaternion.inl:300 Rotate(v) = q·(0, v)·conjugate(q).
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    return assimp_detail::from_ai(assimp_detail::to_ai(q).Rotate(assimp_detail::to_ai(p)));
  }
  // quaternion.inl:170 GetMatrix(); quaternion.inl:107 aiQuaterniont(const aiMatrix3x3t&)
  // (branch on trace > 0, then the largest diagonal entry).
  static Mat3<T> to_matrix(const Quat<T>& q) { return assimp_detail::from_ai(assimp_detail::to_ai(q).GetMatrix()); }
  static Quat<T> from_matrix(const Mat3<T>& m) {
    return assimp_detail::from_ai(aiQuaterniont<T>(assimp_detail::to_ai(m)));
  }
  // matrix3x3.inl:99/74 operator* (row-major product A·B); vector3.inl:57 operator*(aiMatrix3x3t, aiVector3t).
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return assimp_detail::from_ai(assimp_detail::to_ai(a) * assimp_detail::to_ai(b));
  }
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    return assimp_detail::from_ai(assimp_detail::to_ai(a) * assimp_detail::to_ai(v));
  }
  // quaternion.inl:189 aiQuaterniont(aiVector3t axis, TReal angle): the axis normalized by
  // assimp (axis.Normalize()), then (cos(angle/2), sin(angle/2)·axis). Axis first, then angle.
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    return assimp_detail::from_ai(aiQuaterniont<T>(assimp_detail::to_ai(axis), angle));
  }
  // assimp's only axis-angle extractor: aiMatrix4x4t::Decompose(scaling, axis, angle, position)
  // (matrix4x4.inl:471): the quaternion of the matrix, normalized, angle = 2 acos(w) ∈ [0, 2π],
  // axis = v / sqrt(1 − w²), but v left unscaled (not unit) when that sine is below 10e-3
  // (matrix4x4.inl:484-486), i.e. for angles below about 0.02 rad.
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    aiVector3t<T> scaling, axis, position;
    T angle(0);
    assimp_detail::trafo_of(q).Decompose(scaling, axis, angle, position);
    return {assimp_detail::from_ai(axis), angle};
  }
  // matrix3x3.inl:275 aiMatrix3x3t::FromToMatrix(from, to, out) (Möller–Hughes), then the
  // quaternion of that matrix (quaternion.inl:107). Its contract (matrix3x3.h:151) REQUIRES
  // normalized vectors; the catalogue passes any nonzero vectors, so the adapter normalizes both
  // with orient::normalized first (said in library_functions). Its result is row-major despite
  // the comment "a 3x3 matrix in column-major form" (matrix3x3.h:152; checked: x → y gives
  // out.b1 = +1, the image of x in column 0). Note: its temporaries are aiVector3D, i.e. FLOAT
  // (ai_real, defs.h:259), whatever TReal is (matrix3x3.inl:282, :335): in double it is accurate
  // to float only. Library behaviour, left visible.
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    aiMatrix3x3t<T> m;
    const aiVector3t<T> from = assimp_detail::to_ai(orient::normalized(a));
    const aiVector3t<T> to = assimp_detail::to_ai(orient::normalized(b));
    aiMatrix3x3t<T>::FromToMatrix(from, to, m);
    return assimp_detail::from_ai(aiQuaterniont<T>(m));
  }

  // matrix4x4.inl:107 aiMatrix4x4t(scaling, rotation, position), vector3.inl:68 operator*(aiMatrix4x4t, aiVector3t).
  static Vec3<T> transform_apply(const Transform<T>& a, const Vec3<T>& p) {
    return assimp_detail::from_ai(assimp_detail::matrix_of(a) * assimp_detail::to_ai(p));
  }
  // matrix4x4.h:117 operator* (b applied first), then Decompose(scaling, rotation, position).
  static Transform<T> transform_compose(const Transform<T>& a, const Transform<T>& b) {
    return assimp_detail::decomposed(assimp_detail::matrix_of(a) * assimp_detail::matrix_of(b));
  }
  // matrix4x4.h:133 Inverse() (in place, on a copy), then Decompose(scaling, rotation, position).
  static Transform<T> transform_inverse(const Transform<T>& a) {
    aiMatrix4x4t<T> m = assimp_detail::matrix_of(a);
    m.Inverse();
    return assimp_detail::decomposed(m);
  }

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();
  static std::vector<ApiFunction> api_functions();

  /// The assimp function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "aiQuaterniont::operator*"},
            {"conjugate", "aiQuaterniont::Conjugate (in place, on a copy)"},
            {"normalize", "aiQuaterniont::Normalize (in place, on a copy)"},
            {"rotate", "aiQuaterniont::Rotate"},
            {"to_matrix", "aiQuaterniont::GetMatrix"},
            {"from_matrix", "aiQuaterniont(const aiMatrix3x3t&)"},
            {"matrix_multiply", "aiMatrix3x3t::operator*"},
            {"matrix_apply", "operator*(aiMatrix3x3t, aiVector3t)"},
            {"from_axis_angle", "aiQuaterniont(aiVector3t axis, TReal angle)"},
            {"to_axis_angle",
             "aiMatrix4x4t(scaling, aiQuaterniont, position) + "
             "aiMatrix4x4t::Decompose(scaling, axis, angle, position)"},
            {"rotation_between", "aiMatrix3x3t::FromToMatrix + aiQuaterniont(const aiMatrix3x3t&) "
                                 "(inputs normalized by orient::normalized)"},
            {"transform_apply", "aiMatrix4x4t(scaling, rotation, position), operator*(aiMatrix4x4t, aiVector3t)"},
            {"transform_compose", "aiMatrix4x4t::operator*, aiMatrix4x4t::Decompose(scaling, rotation, position)"},
            {"transform_inverse", "aiMatrix4x4t::Inverse, aiMatrix4x4t::Decompose(scaling, rotation, position)"}};
  }

  /// The conventions assimp documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none. Considered (paths relative to /usr/include/assimp) and not declared:
  /// Decompose(scaling, axis, angle, position) ("Receives the output rotation axis.",
  /// matrix4x4.h:168: its angle 2 acos(w) in [0, 2pi] and its zero axis for the identity are not
  /// documented); Decompose(scaling, rotation, position) ("Receives the output rotation as a Euler
  /// angles.", matrix4x4.h:158: no ranges documented; the lock comment "Set angle around oX to 0."
  /// at matrix4x4.inl:457 is orient's choice too); FromToMatrix (matrix3x3.h:149-156: nothing on
  /// antiparallel input).
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }
};

// Euler conventions. Established NUMERICALLY (/tmp program, not kept): 50 random angle triples
// in (−3.1, 3.1), all 24 orient sequences × 6 permutations of the arguments, compared with
// orient::quat_from_euler (agreement to 6e-16 in double, 2e-7 in float; exactly one intrinsic
// sequence and its reversed extrinsic twin match each function), and consistent with the code:
//  * aiMatrix4x4t::FromEulerAnglesXYZ(x, y, z) (matrix4x4.inl:519, comment "mz*my*mx") is
//    orient's EXTRINSIC x-y-z with the angles (x, y, z) in that order: R = Rz(z)·Ry(y)·Rx(x)
//    (equivalently intrinsic z-y-x with (z, y, x)). Its inverse in assimp is
//    aiMatrix4x4t::Decompose(scaling, rotation, position) (matrix4x4.inl:416, comment "M = Rz *
//    Ry * Rx"): y = asin(−m(2,0)) ∈ [−π/2, π/2], x and z from atan2 ∈ (−π, π] (orient's
//    canonical ranges), round trip 3e-15 on 1000 random triples in double. When |cos y| <=
//    machine epsilon it sets x = 0 (the third intrinsic angle, orient's choice) and takes z from
//    m(0,1), m(1,1); there is no lock flag. The matrix goes to a quaternion by
//    aiQuaterniont(aiMatrix3x3t(m4)) (matrix3x3.inl:65, quaternion.inl:107).
//  * The constructor aiQuaterniont(roty, rotz, rotx) (quaternion.h:76; quaternion.inl:151 names
//    the parameters fPitch, fYaw, fRoll) is R = Rz(rotz)·Ry(roty)·Rx(rotx): orient's EXTRINSIC
//    x-y-z again, with orient's angles (θx, θy, θz) = (rotx, roty, rotz), i.e. the arguments
//    are (θy, θz, θx) — neither the order of the axes nor the reverse. assimp has no inverse
//    of this constructor other than the matrix Decompose above, which is already the other
//    convention's from_quat: from_quat is left empty here.
template <class T>
std::vector<EulerConvention<T>> AssimpBackend<T>::euler_conventions() {
  namespace ad = assimp_detail;
  using orient::Axis;
  std::vector<EulerConvention<T>> out;
  {
    EulerConvention<T> c;
    c.sequence = EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z);
    c.functions =
        "aiMatrix4x4t::FromEulerAnglesXYZ + aiQuaterniont(aiMatrix3x3t(m4)), aiMatrix4x4t(scaling, aiQuaterniont, "
        "position) + aiMatrix4x4t::Decompose(scaling, rotation, position)";
    c.to_quat = [](const EulerAngles<T>& e) {
      aiMatrix4x4t<T> m;
      m.FromEulerAnglesXYZ(e[0], e[1], e[2]);
      return ad::from_ai(aiQuaterniont<T>(aiMatrix3x3t<T>(m)));
    };
    c.from_quat = [](const Quat<T>& q) {
      aiVector3t<T> scaling, rotation, position;
      ad::trafo_of(q).Decompose(scaling, rotation, position);
      return EulerAngles<T>{{rotation.x, rotation.y, rotation.z}};
    };
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  {
    EulerConvention<T> c;
    c.sequence = EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z);
    c.functions = "aiQuaterniont(roty, rotz, rotx)";
    // orient's (θx, θy, θz) → the constructor's (roty, rotz, rotx).
    c.to_quat = [](const EulerAngles<T>& e) { return ad::from_ai(aiQuaterniont<T>(e[1], e[2], e[0])); };
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  return out;
}

// Interpolators: aiQuaterniont::Interpolate(out, start, end, factor) (quaternion.inl:222, "a
// spherical interpolation", from gmtl): negates end when the dot is < 0 (quaternion.inl:229-236,
// shortest path); slerp weights sin((1 − t)ω)/sin ω, sin(tω)/sin ω when 1 − cos ω > 0.0001, and
// otherwise the plain lerp weights (1 − t, t) WITHOUT normalization (quaternion.inl:248-253):
// for 1 − cos ω up to 1e-4 the result's norm is short of 1 by up to t(1 − t)·1e-4 = 2.5e-5.
// It claims slerp (unit, shortest path, exact): the laws judge the near-parallel branch.
template <class T>
std::vector<Interpolator<T>> AssimpBackend<T>::interpolators() {
  namespace ad = assimp_detail;
  Interpolator<T> m;
  m.name = "slerp";
  m.functions = "aiQuaterniont::Interpolate";
  m.traits = InterpolatorTraits{};
  m.traits.exact_slerp = true;
  m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
    aiQuaterniont<T> r;
    aiQuaterniont<T>::Interpolate(r, ad::to_ai(p), ad::to_ai(q), t);
    return ad::from_ai(r);
  };
  return {m};
}

// Every public function of assimp's math that takes or returns a rotation (backend.hpp, ApiFunction),
// read from the installed headers (paths under /usr/include: quaternion.h, matrix3x3.h, matrix4x4.h,
// vector3.h/.inl, anim.h, and the C API of cimport.h). The C API functions are compiled into
// libassimp for ai_real = float and each calls the C++ template member named in its entry.
template <class T>
std::vector<ApiFunction> AssimpBackend<T>::api_functions() {
  const std::string q = "assimp/quaternion.h:";
  const std::string m3 = "assimp/matrix3x3.h:";
  const std::string m4 = "assimp/matrix4x4.h:";
  const std::string c = "assimp/cimport.h:";
  const auto c_api = [](const std::string& of) {
    return "C API wrapper (compiled into libassimp, float only) of " + of + ": the same template code";
  };
  return {
      {"aiQuaterniont(TReal pw, TReal px, TReal py, TReal pz)", q + "69", "",
       "the component constructor: the adapter's conversion into assimp, used by every capability"},
      {"aiQuaterniont(const aiMatrix3x3t<TReal>& pRotMatrix)", q + "73", "from_matrix", ""},
      {"aiQuaterniont(TReal roty, TReal rotz, TReal rotx)", q + "76", "euler.to_quat[extrinsic xyz #2]", ""},
      {"aiQuaterniont(aiVector3t<TReal> axis, TReal angle)", q + "79", "from_axis_angle", ""},
      {"aiQuaterniont(aiVector3t<TReal> normalized)", q + "82", "",
       "rebuilds w = sqrt(1 - |v|^2) (0 when negative) from a stored vector part (quaternion.inl:203-215): a "
       "storage format, no capability"},
      {"aiQuaterniont::GetMatrix()", q + "85", "to_matrix", ""},
      {"aiQuaterniont::operator*=(const aiMatrix4x4t<TReal>& mat)", q + "93", "",
       "*this = mat * (*this) (quaternion.inl:89-91): a 4x4 matrix acting on the quaternion's components, not "
       "a rotation composition: no capability"},
      {"aiQuaterniont::Equal(const aiQuaterniont& o, TReal epsilon)", q + "95", "",
       "componentwise comparison with a tolerance: no capability"},
      {"aiQuaterniont::Normalize()", q + "100", "normalize", ""},
      {"aiQuaterniont::Conjugate()", q + "103", "conjugate", ""},
      {"aiQuaterniont::Rotate(const aiVector3t<TReal>& in)", q + "106", "rotate", ""},
      {"aiQuaterniont::operator*(const aiQuaterniont& two)", q + "109", "multiply", ""},
      {"aiQuaterniont::Interpolate(aiQuaterniont& pOut, const aiQuaterniont& pStart, const aiQuaterniont& pEnd, "
       "TReal pFactor)",
       q + "119", "interpolate[slerp]", ""},
      {"aiMatrix3x3t(TReal a1, a2, a3, b1, ..., c3) (nine scalars, row major)", m3 + "78", "",
       "the element constructor: the adapter's conversion into assimp"},
      {"aiMatrix3x3t::operator*=(const aiMatrix3x3t& m)", m3 + "87", "",
       "in-place product; operator* is *this copied and *= m (matrix3x3.inl:99-103): same code as "
       "matrix_multiply"},
      {"aiMatrix3x3t::operator*(const aiMatrix3x3t& m)", m3 + "88", "matrix_multiply", ""},
      {"aiMatrix3x3t::Equal(const aiMatrix3x3t<TReal>& m, TReal epsilon)", m3 + "98", "",
       "componentwise comparison with a tolerance: no capability"},
      {"aiMatrix3x3t(const aiMatrix4x4t<TReal>& pMatrix)", m3 + "107", "",
       "copies the upper 3x3 of a 4x4 (matrix3x3.inl:65): storage, used inside the Euler to_quat"},
      {"aiMatrix3x3t::Transpose()", m3 + "112", "",
       "the transpose (the inverse of a rotation matrix): no capability inverts a matrix"},
      {"aiMatrix3x3t::Inverse()", m3 + "119", "", "general 3x3 inverse: no capability inverts a matrix"},
      {"aiMatrix3x3t::RotationZ(TReal a, aiMatrix3x3t& out)", m3 + "128", "",
       "a rotation about z only: a special case of Rotation(a, axis, out), no capability of its own"},
      {"aiMatrix3x3t::Rotation(TReal a, const aiVector3t<TReal>& axis, aiMatrix3x3t& out)", m3 + "138", "",
       "the matrix form of the (axis, angle) constructor (the primary, mapped as from_axis_angle); no capability "
       "takes an axis-angle to a matrix"},
      {"aiMatrix3x3t::FromToMatrix(const aiVector3t<TReal>& from, const aiVector3t<TReal>& to, aiMatrix3x3t& mtx)",
       m3 + "157", "rotation_between", ""},
      {"aiMatrix4x4t(const aiMatrix3x3t<TReal>& m)", m4 + "87", "", "embeds a 3x3 in a 4x4: storage"},
      {"aiMatrix4x4t(const aiVector3t<TReal>& scaling, const aiQuaterniont<TReal>& rotation, const "
       "aiVector3t<TReal>& position)",
       m4 + "94", "transform_apply", ""},
      {"aiMatrix4x4t::Equal(const aiMatrix4x4t& m, TReal epsilon)", m4 + "113", "",
       "componentwise comparison with a tolerance: no capability"},
      {"aiMatrix4x4t::operator*=(const aiMatrix4x4t& m)", m4 + "116", "",
       "in-place form of operator* (matrix4x4.inl): same code as the product inside transform_compose"},
      {"aiMatrix4x4t::operator*(const aiMatrix4x4t& m)", m4 + "117", "transform_compose", ""},
      {"aiMatrix4x4t::Transpose()", m4 + "126", "", "the 4x4 transpose: no capability"},
      {"aiMatrix4x4t::Inverse()", m4 + "133", "transform_inverse", ""},
      {"aiMatrix4x4t::Decompose(aiVector3t<TReal>& scaling, aiQuaterniont<TReal>& rotation, aiVector3t<TReal>& "
       "position)",
       m4 + "150", "transform_compose", ""},
      {"aiMatrix4x4t::Decompose(aiVector3t<TReal>& pScaling, aiVector3t<TReal>& pRotation, aiVector3t<TReal>& "
       "pPosition)",
       m4 + "161", "euler.from_quat[extrinsic xyz]", ""},
      {"aiMatrix4x4t::Decompose(aiVector3t<TReal>& pScaling, aiVector3t<TReal>& pRotationAxis, TReal& "
       "pRotationAngle, aiVector3t<TReal>& pPosition)",
       m4 + "172", "to_axis_angle", ""},
      {"aiMatrix4x4t::DecomposeNoScaling(aiQuaterniont<TReal>& rotation, aiVector3t<TReal>& position)", m4 + "181",
       "",
       "the quaternion of the upper 3x3 assumed unscaled: aiQuaterniont(aiMatrix3x3t(*this)), the same code as "
       "from_matrix (matrix4x4.inl)"},
      {"aiMatrix4x4t::FromEulerAnglesXYZ(TReal x, TReal y, TReal z)", m4 + "190", "euler.to_quat[extrinsic xyz]", ""},
      {"aiMatrix4x4t::FromEulerAnglesXYZ(const aiVector3t<TReal>& blubb)", m4 + "191", "",
       "calls FromEulerAnglesXYZ(blubb.x, blubb.y, blubb.z) (matrix4x4.inl)"},
      {"aiMatrix4x4t::RotationX(TReal a, aiMatrix4x4t& out), RotationY, RotationZ", m4 + "199", "",
       "rotations about one coordinate axis: special cases of Rotation(a, axis, out), no capability of their own"},
      {"aiMatrix4x4t::Rotation(TReal a, const aiVector3t<TReal>& axis, aiMatrix4x4t& out)", m4 + "224", "",
       "the 4x4 twin of aiMatrix3x3t::Rotation (the matrix form of the (axis, angle) constructor)"},
      {"aiMatrix4x4t::FromToMatrix(const aiVector3t<TReal>& from, const aiVector3t<TReal>& to, aiMatrix4x4t& mtx)",
       m4 + "253", "",
       "embeds aiMatrix3x3t::FromToMatrix in a 4x4 (matrix4x4.inl): same code as rotation_between"},
      {"operator*(const aiMatrix3x3t<TReal>& pMatrix, const aiVector3t<TReal>& pVector)", "assimp/vector3.inl:57",
       "matrix_apply", ""},
      {"operator*(const aiMatrix4x4t<TReal>& pMatrix, const aiVector3t<TReal>& pVector)", "assimp/vector3.inl:68",
       "transform_apply", ""},
      {"aiVector3t::operator*=(const aiMatrix3x3t<TReal>& mat), operator*=(const aiMatrix4x4t<TReal>& mat)",
       "assimp/vector3.h:102", "",
       "*this = mat * (*this) (vector3.inl): the in-place form of the operator* entries"},
      {"Assimp::Interpolator<aiQuaternion>::operator()(aiQuaternion& out, a, b, ai_real d)", "assimp/anim.h:507", "",
       "calls aiQuaternion::Interpolate(out, a, b, d) (anim.h:509): same code as interpolate[slerp], in float"},
      {"aiCreateQuaternionFromMatrix(aiQuaternion* quat, const aiMatrix3x3* mat)", c + "464", "",
       c_api("aiQuaterniont(const aiMatrix3x3t&)")},
      {"aiDecomposeMatrix(const aiMatrix4x4* mat, aiVector3D* scaling, aiQuaternion* rotation, aiVector3D* position)",
       c + "478", "", c_api("aiMatrix4x4t::Decompose(scaling, rotation, position)")},
      {"aiTransposeMatrix3(aiMatrix3x3* mat), aiTransposeMatrix4(aiMatrix4x4* mat)", c + "495", "",
       c_api("aiMatrix3x3t/aiMatrix4x4t::Transpose")},
      {"aiTransformVecByMatrix3(aiVector3D* vec, const aiMatrix3x3* mat)", c + "503", "",
       c_api("operator*(aiMatrix3x3t, aiVector3t)")},
      {"aiTransformVecByMatrix4(aiVector3D* vec, const aiMatrix4x4* mat)", c + "512", "",
       c_api("operator*(aiMatrix4x4t, aiVector3t)")},
      {"aiMultiplyMatrix4(aiMatrix4x4* dst, const aiMatrix4x4* src)", c + "521", "", c_api("aiMatrix4x4t::operator*=")},
      {"aiMultiplyMatrix3(aiMatrix3x3* dst, const aiMatrix3x3* src)", c + "530", "", c_api("aiMatrix3x3t::operator*=")},
      {"aiVector3RotateByQuaternion(aiVector3D* v, const aiQuaternion* q)", c + "835", "",
       c_api("aiQuaterniont::Rotate")},
      {"aiMatrix3FromMatrix4(aiMatrix3x3* dst, const aiMatrix4x4* mat)", c + "844", "",
       c_api("aiMatrix3x3t(const aiMatrix4x4t&)")},
      {"aiMatrix3FromQuaternion(aiMatrix3x3* mat, const aiQuaternion* q)", c + "853", "",
       c_api("aiQuaterniont::GetMatrix")},
      {"aiMatrix3Inverse(aiMatrix3x3* mat)", c + "885", "", c_api("aiMatrix3x3t::Inverse")},
      {"aiMatrix3RotationZ(aiMatrix3x3* mat, const float angle)", c + "900", "", c_api("aiMatrix3x3t::RotationZ")},
      {"aiMatrix3FromRotationAroundAxis(aiMatrix3x3* mat, const aiVector3D* axis, const float angle)", c + "910", "",
       c_api("aiMatrix3x3t::Rotation")},
      {"aiMatrix3FromTo(aiMatrix3x3* mat, const aiVector3D* from, const aiVector3D* to)", c + "930", "",
       c_api("aiMatrix3x3t::FromToMatrix")},
      {"aiMatrix4FromMatrix3(aiMatrix4x4* dst, const aiMatrix3x3* mat)", c + "940", "",
       c_api("aiMatrix4x4t(const aiMatrix3x3t&)")},
      {"aiMatrix4FromScalingQuaternionPosition(aiMatrix4x4* mat, scaling, rotation, position)", c + "951", "",
       c_api("aiMatrix4x4t(scaling, rotation, position)")},
      {"aiMatrix4Inverse(aiMatrix4x4* mat)", c + "994", "", c_api("aiMatrix4x4t::Inverse")},
      {"aiMatrix4DecomposeIntoScalingEulerAnglesPosition(mat, scaling, rotation, position)", c + "1023", "",
       c_api("aiMatrix4x4t::Decompose(scaling, rotation (Euler), position)")},
      {"aiMatrix4DecomposeIntoScalingAxisAnglePosition(mat, scaling, axis, angle, position)", c + "1040", "",
       c_api("aiMatrix4x4t::Decompose(scaling, axis, angle, position)")},
      {"aiMatrix4DecomposeNoScaling(mat, rotation, position)", c + "1055", "",
       c_api("aiMatrix4x4t::DecomposeNoScaling")},
      {"aiMatrix4FromEulerAngles(aiMatrix4x4* mat, float x, float y, float z)", c + "1067", "",
       c_api("aiMatrix4x4t::FromEulerAnglesXYZ")},
      {"aiMatrix4RotationX(aiMatrix4x4* mat, const float angle), aiMatrix4RotationY, aiMatrix4RotationZ", c + "1076",
       "", c_api("aiMatrix4x4t::RotationX/Y/Z")},
      {"aiMatrix4FromRotationAroundAxis(aiMatrix4x4* mat, const aiVector3D* axis, const float angle)", c + "1104", "",
       c_api("aiMatrix4x4t::Rotation")},
      {"aiMatrix4FromTo(aiMatrix4x4* mat, const aiVector3D* from, const aiVector3D* to)", c + "1133", "",
       c_api("aiMatrix4x4t::FromToMatrix")},
      {"aiQuaternionFromEulerAngles(aiQuaternion* q, float x, float y, float z)", c + "1145", "",
       c_api("aiQuaterniont(roty, rotz, rotx)")},
      {"aiQuaternionFromAxisAngle(aiQuaternion* q, const aiVector3D* axis, const float angle)", c + "1155", "",
       c_api("aiQuaterniont(axis, angle)")},
      {"aiQuaternionFromNormalizedQuaternion(aiQuaternion* q, const aiVector3D* normalized)", c + "1166", "",
       c_api("aiQuaterniont(aiVector3t normalized)")},
      {"aiQuaternionAreEqual(const aiQuaternion* a, const aiQuaternion* b), aiQuaternionAreEqualEpsilon", c + "1177",
       "", c_api("aiQuaterniont::operator== / Equal")},
      {"aiQuaternionNormalize(aiQuaternion* q)", c + "1198", "", c_api("aiQuaterniont::Normalize")},
      {"aiQuaternionConjugate(aiQuaternion* q)", c + "1206", "", c_api("aiQuaterniont::Conjugate")},
      {"aiQuaternionMultiply(aiQuaternion* dst, const aiQuaternion* q)", c + "1214", "",
       c_api("aiQuaterniont::operator*")},
      {"aiQuaternionInterpolate(aiQuaternion* dst, const aiQuaternion* start, const aiQuaternion* end, const float "
       "factor)",
       c + "1225", "", c_api("aiQuaterniont::Interpolate")},
  };
}

}  // namespace orientcheck::backends
