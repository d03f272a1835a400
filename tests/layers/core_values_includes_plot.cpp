// Must not compile: the value types of core/ draw nothing; core/plot is above them.
#include "core/plot/svg_plot.hpp"
