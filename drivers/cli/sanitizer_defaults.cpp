// Built into puppet-run only under the sanitizers (PUPPET_SANITIZE). SDL's video starts
// libdbus (to keep the screen saver off while `kinect mimic` plays), and libdbus keeps ~1 KB of
// its own state until dbus_shutdown(), which SDL 2.26 never calls: LeakSanitizer reports it
// in libdbus-1 after a window was open. That is the library's design, not a leak of ours;
// every other allocation stays checked.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libdbus-1.so\n";
}
