/*
 * FMI 2.0 logger trampoline.
 *
 * fmi2CallbackLogger is a C variadic function (printf-style message plus
 * arguments). Stable Rust cannot define a variadic function, so this shim
 * formats the message with vsnprintf and forwards the finished string to the
 * non-variadic Rust function rf_fmi_master_fmi2_log (src/log.rs).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

extern void rf_fmi_master_fmi2_log(void *env, const char *instance_name, unsigned int status,
                                   const char *category, const char *message);

void rf_fmi_master_fmi2_logger(void *env, const char *instance_name, unsigned int status,
                               const char *category, const char *message, ...) {
  char small[1024];
  va_list args;
  int n;

  if (message == NULL) {
    rf_fmi_master_fmi2_log(env, instance_name, status, category, "");
    return;
  }
  va_start(args, message);
  n = vsnprintf(small, sizeof small, message, args);
  va_end(args);
  if (n < 0) {
    /* Formatting failed: pass the raw text on rather than lose it. */
    rf_fmi_master_fmi2_log(env, instance_name, status, category, message);
    return;
  }
  if ((size_t)n < sizeof small) {
    rf_fmi_master_fmi2_log(env, instance_name, status, category, small);
    return;
  }
  {
    char *big = (char *)malloc((size_t)n + 1);
    if (big == NULL) {
      /* Out of memory: the truncated text is better than nothing. */
      rf_fmi_master_fmi2_log(env, instance_name, status, category, small);
      return;
    }
    va_start(args, message);
    vsnprintf(big, (size_t)n + 1, message, args);
    va_end(args);
    rf_fmi_master_fmi2_log(env, instance_name, status, category, big);
    free(big);
  }
}
