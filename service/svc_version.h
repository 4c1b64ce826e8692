/* svc_version.h - the program's version, one place for --version, /healthz and the image. */
#ifndef SVC_VERSION_H
#define SVC_VERSION_H

#define SVC_VERSION "0.1.0"

#endif
