#include "model/section_specs.h"

#include "jobs/clip_sample_job.h"
#include "jobs/regression_job.h"
#include "jobs/synthesis_job.h"
#include "jobs/user_angles_job.h"
#include "model/model_format.h"

namespace puppet::rt::model {
namespace {

constexpr SectionSpec kSpecs[] = {
    {kSectionSettings, "settings", sizeof(ModelSettings), 1},
    {kSectionStrings, "strings", 0, 0xFFFF},
    {kSectionSkeleton, "skeleton", sizeof(SkeletonJoint), 0xFFFF},
    {kSectionRestRotations, "rest rotations", sizeof(QuatQ30), 0xFFFF},
    {kSectionClasses, "classes", sizeof(ModelClass), 0xFFFE},
    {kSectionUserBones, "user bones", sizeof(UserBoneRecord), kUserBoneCount},
    {kSectionRegression, "regression", sizeof(RegressionChannelRecord), 0xFFFF},
    {kSectionSynthesis, "synthesis", sizeof(SynthesisJointRecord), 0xFFFF},
    {kSectionOwnedJoints, "owned joints", 0, 0xFFFE},
    {kSectionClipTable, "clip table", sizeof(ClipEntry), 0xFFFE},
    {kSectionClipData, "clip data", 0, 0xFFFE},
    {kSectionClassifier, "classifier", 0, 1},
};

}  // namespace

const SectionSpec* find_section_spec(uint32_t id) {
  for (const SectionSpec& spec : kSpecs) {
    if (spec.id == id) return &spec;
  }
  return nullptr;
}

const char* section_name(uint32_t id) {
  const SectionSpec* spec = find_section_spec(id);
  return spec ? spec->name : "unknown";
}

}  // namespace puppet::rt::model
