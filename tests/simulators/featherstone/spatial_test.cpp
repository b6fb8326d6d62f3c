// Spatial algebra identities against the dense 6×6 formulas of RBDA chapter 2.
#include "stuntman/featherstone/spatial.hpp"

#include <catch2/catch.hpp>

#include <Eigen/LU>

using namespace stuntman::fs;

namespace {

Transform randomTransform(int seed) {
  std::srand(static_cast<unsigned>(seed));
  const Quat q = Quat(Eigen::Vector4d::Random()).normalized();
  return Transform::make(q.toRotationMatrix(), Vec3::Random());
}

Inertia randomInertia() {
  const Mat3 A = Mat3::Random();
  return Inertia::fromMassComInertia(1.0 + std::abs(Vec3::Random().x()), Vec3::Random(),
                                     A * A.transpose() + 0.1 * Mat3::Identity());
}

}  // namespace

TEST_CASE("Plücker transforms match their dense matrices", "[featherstone][spatial]") {
  for (int s = 1; s <= 20; ++s) {
    const Transform X = randomTransform(s), Y = randomTransform(100 + s);
    const Vec6 m = Vec6::Random(), f = Vec6::Random();
    const Mat6 MX = X.motionMatrix();
    CHECK((X.applyMotion(m) - MX * m).norm() < 1e-12);
    CHECK((X.applyForce(f) - X.forceMatrix() * f).norm() < 1e-12);
    // X^* = X^{-T}
    CHECK((X.forceMatrix() - MX.inverse().transpose()).norm() < 1e-12);
    CHECK((X.inverseApplyMotion(m) - MX.inverse() * m).norm() < 1e-12);
    CHECK((X.transposeApplyForce(f) - MX.transpose() * f).norm() < 1e-12);
    // X inv(X) = 1, and composition is the matrix product.
    CHECK(((X * X.inverse()).motionMatrix() - Mat6::Identity()).norm() < 1e-12);
    CHECK(((X.inverse() * X).motionMatrix() - Mat6::Identity()).norm() < 1e-12);
    CHECK(((X * Y).motionMatrix() - MX * Y.motionMatrix()).norm() < 1e-12);
    CHECK((X.inverse().motionMatrix() - MX.inverse()).norm() < 1e-12);
    // Power is frame invariant: (X m)·(X^* f) = m·f
    CHECK(std::abs(X.applyMotion(m).dot(X.applyForce(f)) - m.dot(f)) < 1e-12);
  }
}

TEST_CASE("crm and crf are dual and match their matrices", "[featherstone][spatial]") {
  for (int s = 0; s < 20; ++s) {
    const Vec6 v = Vec6::Random(), m = Vec6::Random(), f = Vec6::Random();
    CHECK((crossMotion(v, m) - crmMatrix(v) * m).norm() < 1e-12);
    CHECK((crossForce(v, f) - crfMatrix(v) * f).norm() < 1e-12);
    CHECK((crfMatrix(v) + crmMatrix(v).transpose()).norm() < 1e-12);
    // (v × m)·f = -m·(v ×* f)
    CHECK(std::abs(crossMotion(v, m).dot(f) + m.dot(crossForce(v, f))) < 1e-12);
    CHECK(crossMotion(v, v).norm() < 1e-12);
    // X (v×) X^{-1} = (X v)×
    const Transform X = randomTransform(s + 7);
    const Mat6 MX = X.motionMatrix();
    CHECK((MX * crmMatrix(v) * MX.inverse() - crmMatrix(X.applyMotion(v))).norm() < 1e-12);
  }
}

TEST_CASE("Rigid inertia: compact form, apply and transforms match dense formulas", "[featherstone][spatial]") {
  for (int s = 1; s <= 20; ++s) {
    const Inertia I = randomInertia();
    const Transform X = randomTransform(s);
    const Vec6 v = Vec6::Random();
    const Mat6 M = I.matrix();
    CHECK((I.apply(v) - M * v).norm() < 1e-12);
    CHECK((M - M.transpose()).norm() < 1e-12);
    // Ī = I_c + m c×c×^T, and h/m is the centre of mass.
    const Vec3 c = I.com();
    CHECK((c - I.h / I.m).norm() < 1e-15);
    // I_B = X^* I X^{-1}
    const Mat6 dense = X.forceMatrix() * M * X.inverse().motionMatrix();
    CHECK((I.transformed(X).matrix() - dense).norm() < 1e-10);
    // I_A = X^T I_B X
    const Mat6 denseT = X.motionMatrix().transpose() * M * X.motionMatrix();
    CHECK((I.transposeTransformed(X).matrix() - denseT).norm() < 1e-10);
    CHECK((I.transformed(X).transposeTransformed(X).matrix() - M).norm() < 1e-10);
    // Kinetic energy is frame invariant.
    CHECK(std::abs(v.dot(M * v) - X.applyMotion(v).dot(I.transformed(X).apply(X.applyMotion(v)))) < 1e-10);
  }
}

TEST_CASE("Articulated inertia block transform equals X^T IA X", "[featherstone][spatial]") {
  for (int s = 1; s <= 20; ++s) {
    const Transform X = randomTransform(s);
    const Mat6 A = Mat6::Random();
    const Mat6 IA = A * A.transpose();
    const Mat6 dense = X.motionMatrix().transpose() * IA * X.motionMatrix();
    CHECK((transposeTransformInertia(X, IA) - dense).norm() < 1e-10 * (1.0 + dense.norm()));
  }
}

TEST_CASE("axisRotation is the right-handed rotation about the axis", "[featherstone][spatial]") {
  for (int s = 0; s < 10; ++s) {
    const Vec3 axis = Vec3::Random().normalized();
    const double angle = 3.0 * Vec3::Random().x();
    CHECK((axisRotation(axis, angle) - Eigen::AngleAxisd(angle, axis).toRotationMatrix()).norm() < 1e-12);
  }
  CHECK((axisRotation(Vec3::UnitZ(), M_PI / 2) * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-12);
}
