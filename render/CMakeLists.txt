# The off-screen renderer (OSMesa, libpng, FFmpeg) arrives with issue 5.
