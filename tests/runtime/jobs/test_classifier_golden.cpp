// Bit-exactness of the classifier's jobs across targets: FeatureJob, ClassifyJob (RBF on
// PCA, linear on a selection) and SwitchJob run on fixed inputs drawn from raw mt19937_64
// words (a sequence the standard defines), their outputs hashed. Needs the runtime alone, so
// a cross build runs it too. The recorded hash is the x86-64 result (GCC 12 and Clang 14
// give it); a deliberate change of results must record the new one (printed) and say why.
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>
#include <vector>

#include "jobs/classify_job.h"
#include "jobs/features_job.h"
#include "jobs/switch_job.h"
#include "test_classifier_scratch.h"

using namespace puppet::rt;

namespace {

// FNV-1a over the bytes of each value, little-endian.
struct Hash {
  uint64_t state = 0xCBF29CE484222325u;
  void add(uint32_t u) {
    for (int i = 0; i < 4; ++i) state = (state ^ ((u >> (8 * i)) & 0xFFu)) * 0x100000001B3u;
  }
  void add(int32_t v) { add(static_cast<uint32_t>(v)); }
};

// Integers in [-2^(bits-1), 2^(bits-1)) from the top of a raw word.
int32_t draw(std::mt19937_64& rng, int bits) {
  return static_cast<int32_t>(static_cast<int64_t>(rng() >> (64 - bits)) -
                              (int64_t{1} << (bits - 1)));
}

// A standing adult facing the sensor, 2.5 m away (kv1 order, mm).
constexpr Vec3Mm kStanding[kFeatureJoints] = {
    {0, 20, 2560},     {0, 200, 2520},     {0, 450, 2500},     {0, 650, 2500},
    {-180, 430, 2500}, {-200, 150, 2500},  {-210, -100, 2500}, {-210, -180, 2500},
    {180, 430, 2500},  {200, 150, 2500},   {210, -100, 2500},  {210, -180, 2500},
    {-100, 0, 2500},   {-100, -430, 2500}, {-100, -850, 2500}, {-100, -900, 2420},
    {100, 0, 2500},    {100, -430, 2500},  {100, -850, 2500},  {100, -900, 2420}};

// Frames that wander, lose joints, jump and vanish; every feature and flag hashed.
void features(std::mt19937_64& rng, Hash& h) {
  const FeatureParams params = {3, 10, 64, 15, 16384, 2000, 40};
  FeatureState state = {};
  std::vector<FeatureSample> history(params.samples);
  std::vector<q24_t> out(kFeatureCount, 0);
  Vec3Mm drift = {0, 0, 0};
  for (int frame = 0; frame < 3000; ++frame) {
    drift = {drift.x + draw(rng, 4), drift.y + draw(rng, 3), drift.z + draw(rng, 4)};
    const bool vanish = (rng() >> 58) == 0;  // 1 in 64
    const int jump = (rng() >> 57) == 0 ? 1500 : 0;
    Vec3Mm positions[kFeatureJoints];
    uint8_t tracking[kFeatureJoints];
    for (size_t j = 0; j < kFeatureJoints; ++j) {
      const Vec3Mm b = kStanding[j];
      positions[j] = {b.x + drift.x + jump + draw(rng, 8), b.y + drift.y + draw(rng, 8),
                      b.z + drift.z + draw(rng, 8)};
      const uint64_t t = rng() >> 59;  // 0..31
      tracking[j] = vanish || t == 0 ? 0 : t < 3 ? 1 : 2;
    }
    FeatureJob job;
    job.params = &params;
    job.positions = {positions, kFeatureJoints};
    job.tracking = {tracking, kFeatureJoints};
    job.state = &state;
    job.history = {history.data(), history.size()};
    job.features = {out.data(), out.size()};
    REQUIRE(job.Run());
    for (q24_t x : out) h.add(x);
    h.add(uint32_t{state.has_body} | uint32_t{state.accepted} << 8 | state.body_frames << 16);
  }
}

struct Model {
  ClassifierHeader header = {};
  std::vector<int32_t> factors, offsets, rho;
  std::vector<uint16_t> selection;
  std::vector<int16_t> matrix, support_vectors, coefficients;
  std::vector<ClassRecord> classes;

  ClassifierModel view() const {
    return {&header,
            {factors.data(), factors.size()},
            {selection.data(), selection.size()},
            {matrix.data(), matrix.size()},
            {offsets.data(), offsets.size()},
            {classes.data(), classes.size()},
            {support_vectors.data(), support_vectors.size()},
            {coefficients.data(), coefficients.size()},
            {rho.data(), rho.size()}};
  }
};

// Random tables of a valid shape: k classes of 5 vectors each.
Model random_model(std::mt19937_64& rng, bool rbf, uint16_t dims, uint16_t k) {
  Model m;
  ClassifierHeader& h = m.header;
  h.input_dims = kFeatureCount;
  h.dims = dims;
  h.classes = k;
  h.support_vectors = static_cast<uint16_t>(5 * k);
  h.kernel = static_cast<uint8_t>(rbf ? KernelKind::Rbf : KernelKind::Linear);
  h.reduction = static_cast<uint8_t>(rbf ? ReductionKind::Pca : ReductionKind::Selection);
  h.scaled_dims = rbf ? h.input_dims : dims;
  h.factor_shift = 22;
  h.matrix_shift = rbf ? 17 : 0;  // M in (-1/4, 1/4): y moves with the features
  h.sv_shift = 15;
  h.coef_shift = 12;
  h.offset_shift = 24;
  if (rbf) {
    h.gamma_shift = 33;  // gamma in [1/8, 1/4): kernel values well inside (0, 1)
    h.gamma_mantissa = (1u << 30) | static_cast<uint32_t>(rng() >> 34);
  }
  for (size_t j = 0; j < h.scaled_dims; ++j) m.factors.push_back((1 << 21) + draw(rng, 21));
  if (!rbf) {
    for (size_t i = 0; i < dims; ++i)
      m.selection.push_back(static_cast<uint16_t>(rng() >> 56) % kFeatureCount);
  }
  if (rbf) {
    for (size_t e = 0; e < size_t{dims} * h.input_dims; ++e)
      m.matrix.push_back(static_cast<int16_t>(draw(rng, 16)));
  }
  for (size_t i = 0; i < dims; ++i) m.offsets.push_back(draw(rng, 25));
  for (uint16_t c = 0; c < k; ++c) m.classes.push_back({static_cast<uint16_t>((c * 3) % k), 5});
  for (size_t e = 0; e < size_t{h.support_vectors} * dims; ++e)
    m.support_vectors.push_back(static_cast<int16_t>(draw(rng, 16)));
  for (size_t e = 0; e < size_t{k - 1u} * h.support_vectors; ++e)
    m.coefficients.push_back(static_cast<int16_t>(draw(rng, 16)));
  for (size_t p = 0; p < class_pairs(k); ++p) m.rho.push_back(draw(rng, 18));
  return m;
}

// Random features through the model, the winners through the switching rule.
// Returns how many runs the class in force changed (the rule must have been exercised).
int classify_and_switch(std::mt19937_64& rng, const Model& m, Hash& h) {
  puppet::test::ClassifyScratch scratch(m.header);
  std::vector<q24_t> x(kFeatureCount);
  const SwitchParams rule = {6554, 2, 0};
  SwitchState state;
  switch_reset_state(rule, &state);
  int switches = 0;
  for (int run = 0; run < 1500; ++run) {
    for (q24_t& v : x) v = draw(rng, 26);
    REQUIRE(scratch.job(m.view(), x).Run());
    const int32_t winner = scratch.winner;
    for (int32_t d : scratch.decisions) h.add(d);
    h.add(winner);
    SwitchJob s;
    s.params = &rule;
    s.state = &state;
    s.has_body = (rng() >> 61) != 0;
    s.winner = winner;
    s.decision_values = {scratch.decisions.data(), scratch.decisions.size()};
    s.classes = {m.classes.data(), m.classes.size()};
    const int16_t before = state.current;
    REQUIRE(s.Run());
    switches += state.current != before;
    h.add(int32_t{state.current});
  }
  return switches;
}

}  // namespace

TEST_CASE("classifier jobs: the recorded bits on fixed inputs") {
  std::mt19937_64 rng(20261215);
  Hash h;
  features(rng, h);
  const Model rbf = random_model(rng, true, 8, 4);
  const Model linear = random_model(rng, false, 6, 5);
  REQUIRE(rbf.view().valid());
  REQUIRE(linear.view().valid());
  CHECK(classify_and_switch(rng, rbf, h) > 20);
  CHECK(classify_and_switch(rng, linear, h) > 20);
  std::printf("[measured] classifier jobs golden hash 0x%016llx\n",
              static_cast<unsigned long long>(h.state));
  CHECK(h.state == 0x08d9e368bab745e9u);
}
