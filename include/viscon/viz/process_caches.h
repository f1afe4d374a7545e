// Process-wide drawing caches.
#pragma once

namespace viscon {

/// Frees the font and pattern caches that Cairo and fontconfig keep for the whole process
/// once any text has been drawn. They are one-time caches, not leaks, but LeakSanitizer
/// reports them. Call only at the end of a program (or test run) that owns the process,
/// when no Cairo object is alive and no other code will draw again; a library must not
/// call it on behalf of its host.
void releaseDrawingCaches();

}  // namespace viscon
