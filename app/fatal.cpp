#include "app/fatal.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>
#include <string>
#include <string_view>
#include <stdexcept>
#include <system_error>

#include "exporters/temporaries.hpp"

namespace labansim::app {
namespace {

// Set by the first failed allocation of operator new: a terminate without an exception (one
// that met a noexcept function on its way) is then named for what it was.
std::atomic<bool> allocation_failed{false};

constexpr std::string_view kNoMemory = "out of memory (std::bad_alloc) ";
constexpr std::string_view kNoMemoryAdvice =
    ": the run needed more memory than the system gave; lower the frame rate or shorten the "
    "score (docs/cli.md, \"Limits\")";

bool is_bad_alloc(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::bad_alloc&) {
    return true;
  } catch (...) {
    return false;
  }
}

void write_err(std::string_view text) { (void)!::write(STDERR_FILENO, text.data(), text.size()); }

void on_allocation_failure() {
  allocation_failed.store(true);
  std::set_new_handler(nullptr);  // operator new retries once more, then throws std::bad_alloc
}

[[noreturn]] void on_terminate() {
  // A failed malloc (a fiber's stack) leaves ENOMEM; read before anything else can change it.
  const bool no_memory = errno == ENOMEM || allocation_failed.load();
  // The files first: whatever else fails below, nothing is left behind.
  exporters::remove_temporaries_now();
  const std::exception_ptr error = std::current_exception();
  if (error ? is_bad_alloc(error) : no_memory) {
    // Written without allocating: the memory may be gone.
    for (const std::string_view part : {std::string_view("labansim: error: "), kNoMemory,
                                        std::string_view("while running"), kNoMemoryAdvice,
                                        std::string_view("; no output written\n")})
      write_err(part);
    std::_Exit(kFatalExit);
  }
  try {
    const std::string text =
        "labansim: error: " +
        (error ? fatal_message(error, "while running")
               : std::string("stopped by std::terminate") +
                     (std::uncaught_exceptions() > 0
                          ? " (an exception met a running fiber or thread)"
                          : "")) +
        "; no output written\n";
    write_err(text);
  } catch (...) {  // no memory left even for the message
    write_err("labansim: error: out of memory; no output written\n");
  }
  std::_Exit(kFatalExit);
}

}  // namespace

void install_fatal_handlers() {
  std::set_terminate(on_terminate);
  std::set_new_handler(on_allocation_failure);
}

std::string fatal_message(std::exception_ptr error, const std::string& while_doing) {
  try {
    std::rethrow_exception(error);
  } catch (const std::bad_alloc&) {
    return std::string(kNoMemory) + while_doing + std::string(kNoMemoryAdvice);
  } catch (const std::system_error& e) {
    return "a system call failed " + while_doing + ": " + e.what();
  } catch (const std::length_error& e) {
    return "a size limit of the library was reached " + while_doing + ": " + e.what();
  } catch (const std::exception& e) {
    return "an internal error " + while_doing + ": " + e.what();
  } catch (...) {
    return "an unknown exception " + while_doing;
  }
}

}  // namespace labansim::app
