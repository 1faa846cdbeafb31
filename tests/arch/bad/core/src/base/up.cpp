// A base file reaching up to the path folder: a folder-level violation.
#include "model/model.h"
#include "path/solver.h"
