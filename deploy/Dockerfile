# SPDX-License-Identifier: Apache-2.0
# STREAK services image: Debian 12, built from source with Debian's packages, run as non-root.
# Build: docker build -f deploy/Dockerfile -t streak .   (docker-compose.yml does this), or with
# podman and a local debian:12 base: bash deploy/containers.sh (no image registry needed).
FROM debian:12 AS build
COPY deploy/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh --build-only && rm -rf /var/lib/apt/lists/*
COPY . /src
# Portable by default: the image may run on another CPU than the one that built it, and the GTM
# still runs at that CPU's speed (its library is also built for x86-64-v3 and v4, and the loader
# picks the best copy: common/model/CMakeLists.txt). --build-arg STREAK_ARCH=... for one -march.
ARG STREAK_ARCH=""
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DSTREAK_BUILD_TESTS=OFF \
          -DSTREAK_BUILD_BENCH=OFF -DSTREAK_CYCLONE=OFF -DSTREAK_ARCH="${STREAK_ARCH}" \
 && cmake --build /build -j"$(nproc)" \
 && cmake --install /build --prefix /out

FROM debian:12
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends libfastrtps2.9 libfastcdr1 libsqlite3-0 \
      libspdlog1.10 libfmt9 zlib1g gnuplot-nox fastdds-tools openssl \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --create-home --uid 10001 streak \
  && mkdir -p /var/lib/streak/db /var/lib/streak/checkpoints /var/lib/streak/state \
              /var/lib/streak/security /data \
 && for id in ingest graph buffer train predict echo robot; do \
      mkdir -p /var/lib/streak/export/$id; done \
 && chown -R streak:streak /var/lib/streak
COPY --from=build /out/ /usr/local/
# Beside streak-security, which it calls to generate the permissions (docker-compose's certs).
COPY deploy/security/make-certs.sh /usr/local/bin/streak-make-certs
COPY deploy/profiles/ /etc/streak/profiles/
USER streak
WORKDIR /var/lib/streak
# Fast DDS's builtin transports unless the environment says otherwise (compose: STREAK_TRANSPORT,
# STREAK_PEERS; or FASTRTPS_DEFAULT_PROFILES_FILE=/etc/streak/profiles/... for an XML profile).
ENV STREAK_DOMAIN_ID=0 \
    SKIP_DEFAULT_XML_FILE=1
