# Dockerfile - nginx from Debian's package (no registry image can be pulled on the build machines),
# configured by syncplan.conf.template at start.
FROM debian:bookworm-slim
RUN apt-get update \
 && apt-get install -y --no-install-recommends nginx-light gettext-base \
 && apt-get clean && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /etc/nginx/sites-enabled/default \
 && ln -sf /dev/stdout /var/log/nginx/access.log && ln -sf /dev/stderr /var/log/nginx/error.log
COPY syncplan.conf.template /etc/nginx/templates/syncplan.conf.template
ENV NGINX_LISTEN=8080 SYNCPLAN_1=syncplan-1:8080 SYNCPLAN_2=syncplan-2:8080 SYNCPLAN_3=syncplan-3:8080
EXPOSE 8080
STOPSIGNAL SIGQUIT
CMD ["sh", "-c", "envsubst '$NGINX_LISTEN $SYNCPLAN_1 $SYNCPLAN_2 $SYNCPLAN_3' < /etc/nginx/templates/syncplan.conf.template > /etc/nginx/conf.d/syncplan.conf && exec nginx -g 'daemon off;'"]
