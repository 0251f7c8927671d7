/* The joint I/O device plug-in boundary: a C ABI, so that a lab builds its driver out of tree,
 * with any compiler, against this one header (docs/hardware.md, "Writing a joint device
 * driver"). A plug-in is a shared object exporting two symbols:
 *
 *   uint32_t imp_joint_device_abi_version(void);      returns IMP_JOINT_DEVICE_ABI_VERSION
 *   const ImpJointDeviceApi* imp_joint_device_api(void);
 *
 * joint_io refuses a plug-in of another version, with a symbol or function missing, or whose
 * self_check fails, before it creates any DDS entity (exit 2). The simulated plant's device
 * implements the same table inside joint_io (plant_device.h). Units: rad, rad/s, N·m, s. */
#pragma once

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raised on any change of the structures or functions below (never on additions only made
 * through a new version). */
#define IMP_JOINT_DEVICE_ABI_VERSION 1u

/* ImpJointSample.faults: latched by the device while the condition lasts. */
#define IMP_JOINT_FAULT_ESTOP 0x1u     /* the emergency-stop chain is open */
#define IMP_JOINT_FAULT_AMPLIFIER 0x2u /* an amplifier reports a fault (overcurrent, …) */
#define IMP_JOINT_FAULT_ENCODER 0x4u   /* an encoder reports an error: positions unusable */
#define IMP_JOINT_FAULT_LINK 0x8u      /* the device's own link (fieldbus, watchdog) failed */

/* ImpJointSample.flags */
#define IMP_JOINT_SAMPLE_VALID 0x1u        /* positions are finite and plausible */
#define IMP_JOINT_SAMPLE_HAS_VELOCITY 0x2u /* qd_rad_s is measured (else differentiated) */

/** One encoder sample: the device's counter and clock, positions, optional velocities. */
typedef struct ImpJointSample {
  uint64_t seq;       /* the device's sample counter (increasing) */
  double t_s;         /* sample time on the device's clock [s] */
  double q_rad[2];    /* joint positions [rad] */
  double qd_rad_s[2]; /* joint velocities [rad/s] if IMP_JOINT_SAMPLE_HAS_VELOCITY */
  uint32_t flags;     /* IMP_JOINT_SAMPLE_* */
  uint32_t faults;    /* IMP_JOINT_FAULT_*; 0: healthy */
  uint64_t received;  /* samples received so far, this one included (wait_next's `seen`) */
} ImpJointSample;

/** One `joint_io.device.params` entry, as text (the plug-in parses and checks it). */
typedef struct ImpJointDeviceParam {
  const char* key;
  const char* value;
} ImpJointDeviceParam;

/** What joint_io gives a device it creates. */
typedef struct ImpJointDeviceHost {
  void* context; /* the host's own; NULL for a plug-in (the built-in plant device: DDS) */
  void (*log)(void* log_context, const char* line); /* joint_io's log */
  void* log_context;
} ImpJointDeviceHost;

typedef struct ImpJointDevice ImpJointDevice; /* the plug-in's own state, opaque */

/** The device's functions. Every one is required (NULL: refused). Errors are written as text
 * into `error` (at most `error_size` bytes with the terminating 0); an error about one param
 * starts with its key and ": " so that joint_io names its place in the system file. joint_io
 * calls them from one thread, except that no call overlaps destroy. */
typedef struct ImpJointDeviceApi {
  uint32_t abi_version;           /* IMP_JOINT_DEVICE_ABI_VERSION */
  uint32_t size;                  /* sizeof(ImpJointDeviceApi) */
  const char* name;               /* short name for logs ("udp_image") */
  const char* const* param_names; /* the params it accepts, NULL-terminated (others refused) */
  /* Opens the device (socket, card); NULL on failure with `error` written. */
  ImpJointDevice* (*create)(const ImpJointDeviceHost* host, const ImpJointDeviceParam* params,
                            size_t param_count, char* error, size_t error_size);
  void (*destroy)(ImpJointDevice* device);
  /* The start-up self-check, before joint_io touches DDS: the hardware answers, reports no
   * fault, encoders read plausibly. 0: passed. May block up to a second. */
  int (*self_check)(ImpJointDevice* device, char* error, size_t error_size);
  /* 1 once samples can flow (the simulated plant: its DDS writer matched). */
  int (*ready)(ImpJointDevice* device);
  /* Enables (1) or disables (0) the amplifiers; 0: done. joint_io enables once before its first
   * cycle and disables at exit; its hold keeps them enabled (the hold needs torque). */
  int (*enable)(ImpJointDevice* device, int on);
  /* The newest sample into *out; 1 if there is one, 0 if none has come yet. */
  int (*latest)(ImpJointDevice* device, ImpJointSample* out);
  /* Waits up to timeout_ns for a sample beyond the `seen`-th received; 1 and *out if one came. */
  int (*wait_next)(ImpJointDevice* device, uint64_t seen, int64_t timeout_ns, ImpJointSample* out);
  /* The torque answering sample `seq`, already checked, saturated and rate-limited [N·m]. */
  void (*write_torque)(ImpJointDevice* device, uint64_t seq, const double tau_Nm[2]);
  /* Transport-level deadline misses (DDS for the plant; 0 elsewhere), for Diagnostics. */
  uint64_t (*transport_missed)(ImpJointDevice* device);
  /* What it is, for logs ("process image at 10.0.0.7:34980"). */
  void (*describe)(ImpJointDevice* device, char* text, size_t size);
} ImpJointDeviceApi;

typedef uint32_t (*ImpJointDeviceAbiVersionFn)(void);
typedef const ImpJointDeviceApi* (*ImpJointDeviceApiFn)(void);

#ifdef __cplusplus
}
#endif
