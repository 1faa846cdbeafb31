#include <vtkActor.h>
