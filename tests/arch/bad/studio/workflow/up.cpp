// A workflow file reaching up to the run folder; the common folder below it is allowed.
#include "common/log.h"
#include "run/run.h"
