// The synthesis weights: one record per character joint, as SynthesisJob takes them.
#include "jobs/synthesis_job.h"
#include "model/opening.h"

namespace puppet::rt::model {

bool check_synthesis(Opening& o) {
  const uint32_t n = o.view.joint_count;
  SectionBytes s;
  if (!o.require(kSectionSynthesis, n, &s)) return false;
  const SynthesisJointRecord* records = reinterpret_cast<const SynthesisJointRecord*>(s.data);
  for (uint32_t j = 0; j < n; ++j) {
    const SynthesisJointRecord& r = records[j];
    if (r.weight > kWeightOne || (r.flags & ~kSynthesisLayered) != 0 || r.reserved != 0) {
      o.refuse_in(kSectionSynthesis)
          .add("joint ")
          .add(j)
          .add(": weight ")
          .add(uint32_t{r.weight})
          .add(" above 32768, or unknown flags, or a reserved byte not 0");
      return false;
    }
  }
  o.view.synthesis = {records, n};
  return true;
}

}  // namespace puppet::rt::model
