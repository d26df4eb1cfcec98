# openapi-python-client's settings for clients/python (see regenerate.sh).
project_name_override: preshape-client
package_name_override: preshape_client
