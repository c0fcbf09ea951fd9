# SPDX-License-Identifier: Apache-2.0
# STREAK services image: Debian 12, built from source with Debian's packages, run as non-root.
# Build: docker build -f deploy/Dockerfile -t streak .   (docker-compose.yml does this)
FROM debian:12 AS build
COPY deploy/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . /src
# Portable code (no -march): the image may run on another CPU than the one that built it.
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DSTREAK_BUILD_TESTS=OFF \
          -DSTREAK_BUILD_BENCH=OFF \
 && cmake --build /build -j"$(nproc)" \
 && mkdir -p /out/bin \
 && find /build -maxdepth 4 -type f -name 'streak-*' -perm -u+x -exec cp {} /out/bin/ \;

FROM debian:12-slim
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends libfastrtps2.9 libfastcdr1 libsqlite3-0 \
      libspdlog1.10 libfmt9 zlib1g gnuplot-nox fastdds-tools openssl \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --create-home --uid 10001 streak \
  && mkdir -p /var/lib/streak/db /var/lib/streak/checkpoints /var/lib/streak/security /data \
 && chown -R streak:streak /var/lib/streak
COPY --from=build /out/bin/ /usr/local/bin/
# Beside streak-security, which it calls to generate the permissions (docker-compose's certs).
COPY deploy/security/make-certs.sh /usr/local/bin/streak-make-certs
COPY deploy/profiles/ /etc/streak/profiles/
USER streak
WORKDIR /var/lib/streak
ENV STREAK_DOMAIN_ID=0 \
    FASTRTPS_DEFAULT_PROFILES_FILE=/etc/streak/profiles/hosts.xml \
    SKIP_DEFAULT_XML_FILE=1
