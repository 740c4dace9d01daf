// `render` in iastudio-cli: handed to the iastudio-render program beside it, so the other
// commands never load VTK, OSMesa or GL (about 40 shared libraries and 0.3 s a command).

#include "cli_commands.h"

namespace iastudio::cli {

int Commands::runRender() {
  runSibling(backend_ == "osmesa" ? "iastudio-render" : "iastudio-render-gl", argc_, argv_,
             "render");
}

}  // namespace iastudio::cli
