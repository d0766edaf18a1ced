#include "validation/responses/response_set_source.h"

#include "validation/responses/response_builder.h"

namespace biofid::validation {

Responses ResponseSetSource::Get(const LoadedTestCase& test) const {
  return BuildResponses(set_, test);
}

}  // namespace biofid::validation
