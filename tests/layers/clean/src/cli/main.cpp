// Layer-check fixture (never compiled): the command line at the top may include the render
// front door and the analysis layers.
#include "src/analysis/report/report_page.h"
#include "src/render/render.h"
