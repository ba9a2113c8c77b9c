/* What the application needs of its platform: a line of output, and the decimal line
 * where the platform has printf. */
#ifndef INTEGRATOR_PLATFORM_H
#define INTEGRATOR_PLATFORM_H

void platform_write(const char *line);
void platform_write_decimal(const double sigma[3]);

#endif
