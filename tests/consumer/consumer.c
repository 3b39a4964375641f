/* A tiny program built against the INSTALLED libhunting (tests/consumer.cmake).
 * It prints the compile-time and run-time versions and uses a light part of
 * the API; it exits non-zero if anything disagrees. */
#include <hunting/hunting.h>

#include <stdio.h>
#include <string.h>

int main(void)
{
    hunting_vehicle *v = NULL;
    double m = 0.0;
    int rc;
    int failures = 0;
    const char *runtime = hunting_version();
    const char *msg = hunting_strerror(HUNTING_ERANGE);

    printf("hunting consumer (C)\n");
    printf("compile-time version %s (%d)\n", HUNTING_VERSION_STRING, HUNTING_VERSION_NUMBER);
    printf("run-time version %s (%d)\n", runtime, hunting_version_number());
    if (strcmp(runtime, HUNTING_VERSION_STRING) != 0
        || hunting_version_number() != HUNTING_VERSION_NUMBER) {
        printf("FAIL: header and library versions differ\n");
        failures++;
    }

    printf("strerror(HUNTING_ERANGE) = %s\n", msg);
    if (msg == NULL || msg[0] == '\0') {
        printf("FAIL: empty error text\n");
        failures++;
    }

    rc = hunting_vehicle_create(&v);
    if (rc != HUNTING_OK) {
        printf("FAIL: hunting_vehicle_create: %s\n", hunting_strerror(rc));
        return 1;
    }
    rc = hunting_vehicle_get_by_name(v, "m", &m);
    if (rc != HUNTING_OK) {
        printf("FAIL: hunting_vehicle_get_by_name: %s\n", hunting_strerror(rc));
        failures++;
    }
    printf("vehicle m = %g\n", m);
    if (m != 1780.0) {
        printf("FAIL: expected the Table 1 mass 1780\n");
        failures++;
    }
    hunting_vehicle_free(v);
    hunting_vehicle_free(NULL);

    if (failures != 0)
        return 1;
    printf("consumer OK\n");
    return 0;
}
